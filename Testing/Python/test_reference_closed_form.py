# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""The CPU reference renderer against closed-form images (issue: interpolation
core and reference renderer). Bound: 1e-6 per channel, converged mode."""

import math

import numpy as np

import hvtest
from hvtest import check

BOUND = 1e-6
SIZE = [40, 36]
CAM = {"position": [2.9, -2.1, 2.4], "focal_point": [0.45, 0.4, 0.45], "view_up": [0, 0, 1],
       "view_angle": 28.0, "size": SIZE}
GRAY = [[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0]]  # tf(v) = v (grey ramp)


def single_cells():
    """One convex cell with planar faces of each supported type."""
    h = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    yield "tetra", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(10, [0, 1, 2, 3])]
    yield "hexahedron", h, [(12, list(range(8)))]
    yield "voxel", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1), (1, 1, 1)], [(11, list(range(8)))]
    yield "wedge", [(0, 0, 0), (0, 1, 0), (1, 0, 0), (0, 0, 1), (0, 1, 1), (1, 0, 1)], [(13, list(range(6)))]
    yield "pyramid", [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 0.9)], [(14, list(range(5)))]
    for n, t in ((5, 15), (6, 16)):
        ring = [(0.5 + 0.5 * math.cos(2 * math.pi * k / n), 0.5 + 0.5 * math.sin(2 * math.pi * k / n)) for k in range(n)]
        pts = [(x, y, 0.0) for x, y in ring] + [(x, y, 1.0) for x, y in ring]
        yield "%d-gonal prism" % n, pts, [(t, list(range(2 * n)))]
    octa = [(0.5, 0.5, 0), (1, 0.5, 0.5), (0.5, 1, 0.5), (0, 0.5, 0.5), (0.5, 0, 0.5), (0.5, 0.5, 1)]
    faces = []
    ring = [1, 2, 3, 4]
    for k in range(4):
        a, b = ring[k], ring[(k + 1) % 4]
        faces.append([0, b, a])
        faces.append([5, a, b])
    yield "octahedron (polyhedron)", octa, [(42, faces)]
    # A hexahedron as a general polyhedron with quad faces.
    hf = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    yield "hexahedron (polyhedron)", h, [(42, hf)]


def expected_constant(t0, t1, value, f_alpha, u):
    sigma = -math.log(1 - f_alpha) / u
    L = np.clip(t1 - t0, 0, None)
    return value * (1 - np.exp(-sigma * L)), 1 - np.exp(-sigma * L)


def test_single_cells():
    tf = {"colormap": GRAY, "window": [0, 1], "boundary": "none", "focus_opacity": 0.7, "unit_distance": 0.8}
    eye, dirs = hvtest.camera_rays(CAM, *SIZE)
    for name, pts, cells in single_cells():
        g = hvtest.grid_from(pts, cells, point_arrays={"s": [0.6] * len(pts)})
        for scheme in (0, 1, 2):
            img, r = hvtest.render(g, "s", tf, CAM, scheme=scheme)
            t0, t1, _, _ = hvtest.convex_chords(hvtest.cell_planes(g), eye, dirs)
            rgb, a = expected_constant(t0, t1, 0.6, 0.7, 0.8)
            err = max(np.abs(img[..., 0] - rgb).max(), np.abs(img[..., 3] - a).max())
            covered = int((t1 > t0).sum())
            check(err <= BOUND and covered > 50,
                  "constant field in one %s, scheme %d: worst %.2e (bound %.0e), %d pixels hit" % (name, scheme, err, BOUND, covered))


def test_linear_slab():
    """s = x through a mixed slab (hex, wedge, tet); tf(v) = v, constant opacity:
    C = int_0^L sigma e^(-sigma t) (v0 + k t) dt along each ray."""
    split = lambda i, j, k: ("hex", "wedge", "tet")[(i + 2 * j + k) % 3]
    pts, cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (3, 3, 3), split)
    g = hvtest.grid_from(pts, cells, point_arrays={"s": [p[0] for p in pts]})
    f_alpha, u = 0.5, 0.7
    sigma = -math.log(1 - f_alpha) / u
    tf = {"colormap": GRAY, "window": [0, 1], "boundary": "none", "focus_opacity": f_alpha, "unit_distance": u}
    eye, dirs = hvtest.camera_rays(CAM, *SIZE)
    planes = [((-1, 0, 0), 0), ((1, 0, 0), 1), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), 0), ((0, 0, 1), 1)]
    t0, t1, _, _ = hvtest.convex_chords(planes, eye, dirs)
    hit = t1 > t0
    L = np.where(hit, t1 - t0, 0)
    v0 = eye[0] + np.where(hit, t0, 0) * dirs[..., 0]
    k = dirs[..., 0]
    e = np.exp(-sigma * L)
    expected = v0 * (1 - e) + k * (1 - e * (1 + sigma * L)) / sigma
    for scheme in (0, 1, 2):
        img, r = hvtest.render(g, "s", tf, CAM, scheme=scheme, tolerance=2e-7)
        err = np.abs(img[..., 0] - expected).max()
        check(err <= BOUND, "linear field through a mixed slab, scheme %d: worst %.2e (bound %.0e) after %d refinements"
              % (scheme, err, BOUND, r.GetLastRefinements()))


def composite(events):
    """Front-to-back compositing of (alpha, colour) events, independently restated."""
    C = np.zeros(events[0][1].shape) if events else 0.0
    A = np.zeros(events[0][0].shape) if events else 0.0
    for alpha, color in events:
        C = C + (1 - A) * alpha * color
        A = A + (1 - A) * alpha
    return C, A


def silhouette(normal, dirs, c_alpha):
    nv = np.abs(dirs @ np.asarray(normal, float))
    return (1 - nv) ** 4 * c_alpha


def test_cube_silhouette():
    pts, cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    g = hvtest.grid_from(pts, cells, point_arrays={"s": [0.5] * len(pts)})
    for mode in ("silhouette", "surface"):
        tf = {"colormap": GRAY, "boundary": mode, "focus_opacity": 0.0, "context_opacity": 0.6,
              "boundary_color": [1.0, 0.5, 0.25]}
        img, _ = hvtest.render(g, "s", tf, CAM)
        eye, dirs = hvtest.camera_rays(CAM, *SIZE)
        planes = [((-1, 0, 0), 0), ((1, 0, 0), 1), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), 0), ((0, 0, 1), 1)]
        t0, t1, f0, f1 = hvtest.convex_chords(planes, eye, dirs)
        hit = t1 > t0
        n0 = np.array([planes[f][0] for f in f0.ravel()], float).reshape(dirs.shape)
        n1 = np.array([planes[f][0] for f in f1.ravel()], float).reshape(dirs.shape)
        nv0 = np.abs((dirs * n0).sum(-1))
        nv1 = np.abs((dirs * n1).sum(-1))
        bc = np.array([1.0, 0.5, 0.25])
        if mode == "silhouette":
            a0, a1 = (1 - nv0) ** 4 * 0.6, (1 - nv1) ** 4 * 0.6
            c0 = c1 = bc
            c0, c1 = np.broadcast_to(bc, dirs.shape), np.broadcast_to(bc, dirs.shape)
        else:
            a0 = a1 = np.full(nv0.shape, 0.6)
            c0 = bc * (0.2 + 0.8 * nv0)[..., None]
            c1 = bc * (0.2 + 0.8 * nv1)[..., None]
        a0 = np.where(hit, a0, 0)
        a1 = np.where(hit, a1, 0)
        C, A = composite([(a0[..., None], c0), (a1[..., None], c1)])
        err = max(np.abs(img[..., :3] - C).max(), np.abs(img[..., 3] - A[..., 0]).max())
        check(err <= BOUND, "%s boundary of a cube (both crossings): worst %.2e (bound %.0e)" % (mode, err, BOUND))


def test_nonconvex_four_crossings():
    """A U-shaped mesh (two legs joined at the bottom): rays through both legs cross
    the boundary four times; constant field, silhouettes on."""
    keep = lambda i, j, k: not (i == 1 and k >= 1)
    pts, cells = hvtest.box_grid((0, 0, 0), (1.5, 1, 1.5), (3, 1, 3))
    # Remove the cubes of the notch (middle column, upper two layers).
    idx = 0
    kept = []
    for k in range(3):
        for j in range(1):
            for i in range(3):
                if keep(i, j, k):
                    kept.append(cells[idx])
                idx += 1
    g = hvtest.grid_from(pts, kept, point_arrays={"s": [0.8] * len(pts)})
    cam = {"position": [-3.0, 0.4, 1.1], "focal_point": [0.75, 0.5, 1.0], "view_up": [0, 0, 1],
           "view_angle": 20.0, "size": [30, 30]}
    f_alpha, u, c_alpha = 0.4, 1.0, 0.5
    tf = {"colormap": GRAY, "window": [0, 1], "boundary": "silhouette", "focus_opacity": f_alpha,
          "context_opacity": c_alpha, "unit_distance": u}
    img, r = hvtest.render(g, "s", tf, cam)
    eye, dirs = hvtest.camera_rays(cam, 30, 30)
    sigma = -math.log(1 - f_alpha) / u
    # The mesh above z = 0.5 is two convex legs; below it, one box.
    legs = [[((-1, 0, 0), 0), ((1, 0, 0), 0.5), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), -0.5), ((0, 0, 1), 1.5)],
            [((-1, 0, 0), -1.0), ((1, 0, 0), 1.5), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), -0.5), ((0, 0, 1), 1.5)]]
    events = []
    four = np.ones(dirs.shape[:2], bool)
    for planes in legs:
        t0, t1, f0, f1 = hvtest.convex_chords(planes, eye, dirs)
        hit = t1 > t0
        # Rays leaving a leg through its plane z = 0.5 continue into the bottom box: not four crossings.
        four &= hit & (eye[2] + t0 * dirs[..., 2] > 0.5 + 1e-6) & (eye[2] + t1 * dirs[..., 2] > 0.5 + 1e-6)
        n0 = np.array([planes[f][0] for f in f0.ravel()], float).reshape(dirs.shape)
        n1 = np.array([planes[f][0] for f in f1.ravel()], float).reshape(dirs.shape)
        a0 = (1 - np.abs((dirs * n0).sum(-1))) ** 4 * c_alpha
        a1 = (1 - np.abs((dirs * n1).sum(-1))) ** 4 * c_alpha
        L = np.where(hit, t1 - t0, 0)
        av = 1 - np.exp(-sigma * L)
        white = np.ones(dirs.shape)
        events += [(a0[..., None], white), (av[..., None], 0.8 * white), (a1[..., None], white)]
    C, A = composite(events)
    diff = np.abs(img[..., 0] - C[..., 0])
    err = diff[four].max()
    check(four.sum() > 100 and err <= BOUND,
          "non-convex mesh, %d rays with four boundary crossings: worst %.2e (bound %.0e)" % (four.sum(), err, BOUND))


def test_touching_meshes():
    """Two boxes that touch at x = 1 with their own points (duplicated interface
    faces): rays get four boundary samples, two of them at the interface."""
    pa, ca = hvtest.box_grid((0, 0, 0), (1, 1, 1), (2, 2, 2))
    pb, cb = hvtest.box_grid((1, 0, 0), (2, 1, 1), (2, 2, 2))
    off = len(pa)
    cells = ca + [(t, [i + off for i in ids]) for t, ids in cb]
    s = [0.3] * len(pa) + [0.9] * len(pb)
    g = hvtest.grid_from(pa + pb, cells, point_arrays={"s": s})
    cam = {"position": [-2.5, 0.3, 0.6], "focal_point": [1.0, 0.5, 0.5], "view_up": [0, 0, 1],
           "view_angle": 18.0, "size": [30, 30]}
    f_alpha, u, c_alpha = 0.3, 1.0, 0.7
    tf = {"colormap": GRAY, "window": [0, 1], "boundary": "silhouette", "focus_opacity": f_alpha,
          "context_opacity": c_alpha, "unit_distance": u}
    img, _ = hvtest.render(g, "s", tf, cam)
    eye, dirs = hvtest.camera_rays(cam, 30, 30)
    sigma = -math.log(1 - f_alpha) / u
    events = []
    through = np.ones(dirs.shape[:2], bool)
    for x0, x1, value in ((0, 1, 0.3), (1, 2, 0.9)):
        planes = [((-1, 0, 0), -x0), ((1, 0, 0), x1), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), 0), ((0, 0, 1), 1)]
        t0, t1, f0, f1 = hvtest.convex_chords(planes, eye, dirs)
        hit = t1 > t0
        through &= hit
        n0 = np.array([planes[f][0] for f in f0.ravel()], float).reshape(dirs.shape)
        n1 = np.array([planes[f][0] for f in f1.ravel()], float).reshape(dirs.shape)
        a0 = np.where(hit, (1 - np.abs((dirs * n0).sum(-1))) ** 4 * c_alpha, 0)
        a1 = np.where(hit, (1 - np.abs((dirs * n1).sum(-1))) ** 4 * c_alpha, 0)
        av = 1 - np.exp(-sigma * np.where(hit, t1 - t0, 0))
        white = np.ones(dirs.shape)
        events += [(a0[..., None], white), (av[..., None], value * white), (a1[..., None], white)]
    C, A = composite(events)
    err = np.abs(img[..., 0] - C[..., 0]).max()
    check(through.sum() > 100 and err <= BOUND,
          "two touching meshes (%d rays through both): worst %.2e (bound %.0e)" % (through.sum(), err, BOUND))


def test_optical_models_and_doi():
    """Constant s and DOI in one hexahedron: both optical models, DOI from a point
    array, a cell array and a brush, against eq. 5-9 of optical-model.md."""
    pts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    eye, dirs = hvtest.camera_rays(CAM, *SIZE)
    g0 = hvtest.grid_from(pts, [(12, list(range(8)))], point_arrays={"s": [0.25] * 8, "d": [0.4] * 8},
                          cell_arrays={"cd": [0.4], "cs": [0.25]})
    t0, t1, _, _ = hvtest.convex_chords(hvtest.cell_planes(g0), eye, dirs)
    L = np.clip(t1 - t0, 0, None)
    colormap = [[0.0, 0.1, 0.2, 0.3], [1.0, 0.9, 0.6, 0.5]]
    tf_v = np.array([0.1, 0.2, 0.3]) + 0.25 * (np.array([0.9, 0.6, 0.5]) - np.array([0.1, 0.2, 0.3]))
    f_alpha, c_l, u = 0.6, 0.3, 0.9
    cases = [
        ("emission-absorption, point DOI", "emission-absorption", "d", "s", 0.4),
        ("emission-absorption, cell DOI", "emission-absorption", "cd", "s", 0.4),
        ("emission-absorption, cell scalar", "emission-absorption", "d", "cs", 0.4),
        ("iso, point DOI", "iso", "d", "s", 0.4 * 0.5),  # t01(0.25) = 0.5
        ("emission-absorption, brush DOI", "emission-absorption",
         {"brushes": [{"array": "s", "range": [0.5, 0.6], "smooth": 0.5}]}, "s", 1 - (3 * 0.5 ** 2 - 2 * 0.5 ** 3)),  # distance 0.25 = half the smooth width
    ]
    for label, model, doi, array, weight in cases:
        tf = {"colormap": colormap, "window": [0, 1], "boundary": "none", "focus_opacity": f_alpha,
              "context_luminance": c_l, "unit_distance": u, "optical_model": model, "doi": doi}
        img, _ = hvtest.render(g0, array, tf, CAM)
        a = weight * f_alpha
        c = weight * tf_v + (1 - weight) * c_l
        sigma = -math.log(1 - a) / u
        alpha = 1 - np.exp(-sigma * L)
        err = max(np.abs(img[..., :3] - alpha[..., None] * c).max(), np.abs(img[..., 3] - alpha).max())
        check(err <= BOUND, "%s: worst %.2e (bound %.0e)" % (label, err, BOUND))


def test_camera_inside():
    """The camera inside a box mesh: the volume starts at the eye; one boundary
    sample where each ray leaves."""
    pts, cells = hvtest.box_grid((0, 0, 0), (1, 1, 1), (3, 3, 3), lambda i, j, k: ("hex", "tet", "wedge")[(i + j + k) % 3])
    g = hvtest.grid_from(pts, cells, point_arrays={"s": [0.7] * len(pts)})
    cam = {"position": [0.31, 0.42, 0.47], "focal_point": [1.0, 0.6, 0.55], "view_up": [0, 0, 1],
           "view_angle": 60.0, "size": [30, 30]}
    f_alpha, u, c_alpha = 0.5, 0.6, 0.4
    tf = {"colormap": GRAY, "window": [0, 1], "boundary": "silhouette", "focus_opacity": f_alpha,
          "context_opacity": c_alpha, "unit_distance": u}
    img, _ = hvtest.render(g, "s", tf, cam)
    eye, dirs = hvtest.camera_rays(cam, 30, 30)
    planes = [((-1, 0, 0), 0), ((1, 0, 0), 1), ((0, -1, 0), 0), ((0, 1, 0), 1), ((0, 0, -1), 0), ((0, 0, 1), 1)]
    _, t1, _, f1 = hvtest.convex_chords(planes, eye, dirs)
    n1 = np.array([planes[f][0] for f in f1.ravel()], float).reshape(dirs.shape)
    sigma = -math.log(1 - f_alpha) / u
    av = 1 - np.exp(-sigma * t1)
    ab = (1 - np.abs((dirs * n1).sum(-1))) ** 4 * c_alpha
    white = np.ones(dirs.shape)
    C, A = composite([(av[..., None], 0.7 * white), (ab[..., None], white)])
    err = max(np.abs(img[..., 0] - C[..., 0]).max(), np.abs(img[..., 3] - A[..., 0]).max())
    check(err <= BOUND, "camera inside the mesh: worst %.2e (bound %.0e)" % (err, BOUND))


if __name__ == "__main__":
  test_single_cells()
  test_linear_slab()
  test_cube_silhouette()
  test_nonconvex_four_crossings()
  test_touching_meshes()
  test_optical_models_and_doi()
  test_camera_inside()
  hvtest.finish()
