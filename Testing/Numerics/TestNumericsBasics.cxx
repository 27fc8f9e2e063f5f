// SPDX-License-Identifier: BSD-3-Clause
// Face tables, the global triangulation rule, and the basic properties of every
// scheme on every shape: partition of unity, linear precision, Lagrange property,
// reduction to 2D barycentrics on faces, non-negativity in convex cells, agreement
// of the schemes on linear fields, isoparametric reproduction of trilinear fields.
#include "hvTestProperties.h"
#include "hvLinearFit.h"

#include <map>
#include <set>

using namespace hvtest;

namespace
{
/// Every directed edge of the face loops appears once and its reverse once
/// (closed, consistently oriented), and V - E + F = 2.
bool ClosedOriented(const std::vector<std::vector<int>>& faces, int npts)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& f : faces)
  {
    for (size_t k = 0; k < f.size(); ++k)
    {
      ++directed[{ f[k], f[(k + 1) % f.size()] }];
    }
  }
  std::set<std::pair<int, int>> undirected;
  for (const auto& e : directed)
  {
    if (e.second != 1 || directed.count({ e.first.second, e.first.first }) != 1)
    {
      return false;
    }
    undirected.insert(
      { std::min(e.first.first, e.first.second), std::max(e.first.first, e.first.second) });
  }
  return npts - static_cast<int>(undirected.size()) + static_cast<int>(faces.size()) == 2;
}

/// Every loop of an undistorted reference cell is a planar convex polygon
/// turning the same way at every corner (catches bow-ties such as VTK's pixel
/// point order, which is not a loop).
bool ConvexLoops(const Cell& c)
{
  for (const auto& f : c.Faces())
  {
    const size_t n = f.size();
    dvec3 normal(0.0);
    for (size_t k = 0; k < n; ++k)
    {
      normal += glm::cross(c.pts[f[k]], c.pts[f[(k + 1) % n]]); // Newell
    }
    for (size_t k = 0; k < n; ++k)
    {
      const dvec3 a = c.pts[f[k]], b = c.pts[f[(k + 1) % n]], d = c.pts[f[(k + 2) % n]];
      if (glm::dot(glm::cross(b - a, d - b), normal) <= 0 ||
        std::abs(glm::dot(glm::normalize(normal), a - c.pts[f[0]])) > 1e-12)
      {
        return false;
      }
    }
  }
  return true;
}

void Tables(Report& r)
{
  for (const Cell& c : AllShapes())
  {
    r.Expect(ClosedOriented(c.Faces(), c.N()), "faces closed and consistently oriented: " + c.name);
    r.Expect(ConvexLoops(c), "faces are planar convex loops: " + c.name);
    hv::PreparedCell<double> pc;
    const bool ok = c.Prepare(pc);
    r.Expect(ok && !pc.inverted && !pc.degenerate && pc.volume > 0,
      "reference " + c.name + " outward (positive volume, not inverted)");
  }
  // VTK's parametric wedge is the "other" orientation (vtkCellValidator: faces
  // oriented incorrectly): it must be reported as inverted.
  Cell w = ReferenceCell(hv::Wedge);
  w.pts = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 } };
  hv::PreparedCell<double> pw;
  w.Prepare(pw);
  r.Expect(
    pw.inverted && std::abs(pw.volume + 0.5) < 1e-12, "VTK parametric wedge detected as inverted");
}

void Triangulation(Report& r)
{
  // Quad with global ids: the diagonal goes through the smallest id, whatever
  // the loop's start and direction (as the neighbour sees it).
  const long long ids[4] = { 40, 12, 33, 57 };
  auto diagonal = [](const std::vector<hv::Triangle>& t)
  {
    std::set<int> a(t[0].v, t[0].v + 3), b(t[1].v, t[1].v + 3);
    std::vector<int> common;
    for (int v : a)
    {
      if (b.count(v))
      {
        common.push_back(v);
      }
    }
    return common;
  };
  bool same = true;
  for (int start = 0; start < 4; ++start)
  {
    for (int dir : { 1, -1 })
    {
      int loop[4];
      for (int k = 0; k < 4; ++k)
      {
        loop[k] = ((start + dir * k) % 4 + 4) % 4;
      }
      std::vector<hv::Triangle> t;
      hv::TriangulateFace(loop, 4, ids, t, 0);
      same = same && t.size() == 2 && diagonal(t) == std::vector<int>{ 1, 3 };
    }
  }
  r.Expect(same, "quad diagonal through smallest global id, any loop start/direction");
  int loop[4] = { 0, 1, 2, 3 };
  const int forced[2] = { 0, 2 };
  std::vector<hv::Triangle> t;
  hv::TriangulateFace(loop, 4, ids, t, 0, forced);
  r.Expect(diagonal(t) == std::vector<int>{ 0, 2 }, "forced diagonal overrides the global rule");
  const int pent[5] = { 0, 1, 2, 3, 4 };
  const long long pids[5] = { 9, 7, 3, 8, 5 };
  t.clear();
  hv::TriangulateFace(pent, 5, pids, t, 3);
  bool fan = t.size() == 3;
  for (const hv::Triangle& tri : t)
  {
    fan = fan && tri.v[0] == 2 && tri.face == 3;
  }
  r.Expect(fan, "pentagon fanned from its smallest global id");
}

template <typename Real>
void Properties(Report& r)
{
  const char* rn = RealName(Real());
  Rng rng(1234);
  for (const Cell& ref : AllShapes())
  {
    for (double warp : { 0.0, 0.1 })
    {
      const Cell c = warp > 0 ? Warp(ref, warp, rng) : ref;
      const std::string tag = std::string(rn) + " " + c.name + (warp > 0 ? " warped" : "");
      for (hv::Scheme s : { hv::Scheme::MeanValue, hv::Scheme::Isoparametric, hv::Scheme::Linear })
      {
        const std::string st = std::string(SchemeName(s)) + " " + tag;
        Measure pu{ "partition of unity " + st, Bounds<Real>::Partition };
        Measure lp{ "linear precision interior " + st, SchemeBound<Real>(s, Bounds<Real>::Linear) };
        Measure lg{ "Lagrange at vertices " + st, SchemeBound<Real>(s, Bounds<Real>::Lagrange) };
        InteriorProperties<Real>(c, s, rng, 300, pu, lp);
        LagrangeProperty<Real>(c, s, lg);
        r.Print(pu);
        r.Print(lp);
        r.Print(lg);
        if (s != hv::Scheme::Isoparametric || c.type == hv::Tetra)
        {
          Measure fr{ "face values = 2D barycentrics " + st, Bounds<Real>::Agree };
          FaceReduction<Real>(c, s, rng, 20, fr);
          r.Print(fr);
        }
        if (warp == 0 && (s != hv::Scheme::Isoparametric || c.type != hv::Polyhedron))
        {
          Measure nn{ "non-negative weights (convex) " + st, Bounds<Real>::Negative };
          NonNegative<Real>(c, s, rng, 300, nn);
          r.Print(nn);
        }
      }
      // All schemes interpolate a linear field exactly: compare them directly.
      Measure ag{ "schemes agree on a linear field " + tag, Bounds<Real>::Newton };
      hv::PreparedCell<Real> pc;
      c.Prepare(pc);
      std::vector<Real> f(c.N());
      const dvec3 grad = rng.Direction();
      for (int i = 0; i < c.N(); ++i)
      {
        f[i] = Real(glm::dot(grad, (c.pts[i] - c.pts[0]) / c.Size()));
      }
      for (int k = 0; k < 200; ++k)
      {
        const auto x = hv::ToLocal(pc, InteriorPoint(c, rng));
        const double m = hv::Interpolate(hv::Scheme::MeanValue, pc, x, f.data());
        ag.Add(std::abs(m - hv::Interpolate(hv::Scheme::Isoparametric, pc, x, f.data())));
        ag.Add(std::abs(m - hv::Interpolate(hv::Scheme::Linear, pc, x, f.data())));
      }
      r.Print(ag);
    }
  }
}

/// Isoparametric weights reproduce trilinear fields: in x, y, z on boxes (the
/// map is affine there), in the parametric coordinates on warped hexahedra.
template <typename Real>
void Trilinear(Report& r)
{
  const char* rn = RealName(Real());
  Rng rng(99);
  Measure box{ std::string("iso reproduces trilinear fields, ") + rn + " boxes",
    Bounds<Real>::Agree };
  Measure warped{ std::string("iso reproduces parametric trilinear fields, ") + rn +
      " warped hexes",
    Bounds<Real>::Newton };
  Measure pcm{ std::string("iso parametric coordinates, ") + rn + " warped hexes",
    Bounds<Real>::Newton };
  for (int n = 0; n < 200; ++n)
  {
    double coef[8];
    for (double& a : coef)
    {
      a = rng.Uniform(-1, 1);
    }
    auto tri = [&](const dvec3& p)
    {
      return coef[0] + coef[1] * p.x + coef[2] * p.y + coef[3] * p.z + coef[4] * p.x * p.y +
        coef[5] * p.y * p.z + coef[6] * p.z * p.x + coef[7] * p.x * p.y * p.z;
    };
    const dvec3 ext(rng.Uniform(0.2, 2), rng.Uniform(0.2, 2), rng.Uniform(0.2, 2));
    const dvec3 off(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const bool voxel = n % 2;
    Cell c = ReferenceCell(voxel ? hv::Voxel : hv::Hexahedron);
    for (dvec3& p : c.pts)
    {
      p = off + ext * p;
    }
    hv::PreparedCell<Real> pc;
    c.Prepare(pc);
    std::vector<Real> f(8);
    for (int i = 0; i < 8; ++i)
    {
      f[i] = Real(tri((c.pts[i] - off) / ext));
    }
    for (int k = 0; k < 20; ++k)
    {
      const dvec3 x = InteriorPoint(c, rng);
      box.Add(
        std::abs(hv::Interpolate(hv::Scheme::Isoparametric, pc, hv::ToLocal(pc, x), f.data()) -
          tri((x - off) / ext)));
    }
    Cell h = Warp(ReferenceCell(hv::Hexahedron), 0.1, rng);
    hv::PreparedCell<Real> ph;
    h.Prepare(ph);
    const Cell unit = ReferenceCell(hv::Hexahedron);
    for (int i = 0; i < 8; ++i)
    {
      f[i] = Real(tri(unit.pts[i]));
    }
    for (int k = 0; k < 20; ++k)
    {
      double pcd[3] = { rng.Uniform(), rng.Uniform(), rng.Uniform() }, sf[8];
      hv::ShapeFunctions<double>(hv::Hexahedron, pcd, sf);
      dvec3 x(0.0);
      for (int i = 0; i < 8; ++i)
      {
        x += sf[i] * h.pts[i];
      }
      Real w[8], pcr[3];
      hv::IsoparametricWeights(ph, hv::ToLocal(ph, x), w, pcr);
      double v = 0;
      for (int i = 0; i < 8; ++i)
      {
        v += double(w[i]) * double(f[i]);
      }
      warped.Add(std::abs(v - tri(dvec3(pcd[0], pcd[1], pcd[2]))));
      for (int j = 0; j < 3; ++j)
      {
        pcm.Add(std::abs(double(pcr[j]) - pcd[j]));
      }
    }
  }
  r.Print(box);
  r.Print(warped);
  r.Print(pcm);
}
}

/// LinearFitDeviation (hvLinearFit.h): 0 for a linear field on a warped hexahedron,
/// the known residual of x*y on the unit cube's corners (1/4 at every corner), and
/// infinity without a unique fit (flat points, a NaN value).
void LinearFit(Report& r)
{
  const double corners[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  std::vector<glm::dvec3> p, flat;
  std::vector<double> linear, product;
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec3 x(corners[i][0], corners[i][1], corners[i][2]);
    const glm::dvec3 w = x + 0.1 * glm::dvec3(std::sin(3.0 * i), std::cos(5.0 * i), std::sin(i));
    p.push_back(1e3 * w + glm::dvec3(1e6, -2e6, 5e5)); // far from the origin, large
    flat.push_back(glm::dvec3(x.x, x.y, 0.0));
    linear.push_back(2.0 - 0.5 * p.back().x + 0.25 * p.back().y + 1e-3 * p.back().z);
    product.push_back(x.x * x.y);
  }
  const double dLinear = hv::LinearFitDeviation(p.data(), linear.data(), 8);
  std::vector<glm::dvec3> cube;
  for (auto& c : corners)
  {
    cube.push_back(glm::dvec3(c[0], c[1], c[2]));
  }
  const double dProduct = hv::LinearFitDeviation(cube.data(), product.data(), 8);
  std::vector<double> nan = product;
  nan[3] = std::nan("");
  r.Expect(dLinear < 1e-9 * 1e3, "linear fit: a linear field deviates by " + std::to_string(dLinear));
  r.Expect(std::fabs(dProduct - 0.25) < 1e-12, "linear fit: x*y on the cube deviates by 1/4");
  r.Expect(std::isinf(hv::LinearFitDeviation(flat.data(), product.data(), 8)) &&
      std::isinf(hv::LinearFitDeviation(cube.data(), nan.data(), 8)) &&
      std::isinf(hv::LinearFitDeviation(cube.data(), product.data(), 3)),
    "linear fit: flat points, a NaN value or fewer than 4 points give no fit");
}

int main()
{
  Report r;
  LinearFit(r);
  Tables(r);
  Triangulation(r);
  Properties<double>(r);
  Properties<float>(r);
  Trilinear<double>(r);
  Trilinear<float>(r);
  return r.Exit();
}
