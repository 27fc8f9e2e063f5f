// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
//VTK::System::Dec
//HV::Extensions
// HybridVolume walk pass, fragment shader (one full-screen triangle per depth peel)
// of unstructured bricks.
//
// The ray of this pixel (pixel centre, unit direction, t = distance from the eye, as
// the CPU reference renderer casts it) enters the mesh through the boundary triangle
// the entry pass found, then walks from cell to cell: in each cell it leaves through
// the nearest face triangle with an outward normal along the ray (watertight
// ray/triangle test of Woop, Benthin and Wald in float), steps to the neighbour cell
// across that triangle, and ends at a boundary triangle. Between the face crossings
// (exact barycentric values) the chosen scheme is sampled at t = k * ll and the
// optical model is integrated with midpoint sub-samples every lc, composited front
// to back with the opacity-to-extinction rule of optical-model.md. Boundary samples
// are composited at the entry and at the exit. It mirrors hvRayCaster.cxx /
// hvOptics.h (double on the CPU) operation for operation in float; interpolation
// mirrors Filters/Core (float variant). The defines below select the code paths.
//HV::Defines

uniform isampler2D in_entry; // entry triangle of this peel, -1 none
uniform float in_ll;         // world units
uniform int in_maxSteps;

layout(location = 0) out vec4 fragOutput0;  // premultiplied RGBA of this peel
layout(location = 1) out ivec2 fragOutput1; // (floatBitsToInt(exit t), entry triangle)
                                            // or, at the step cap, (3e38, HV_EXIT_STEP_CAPPED)

//HV::Ray::Dec
//HV::Optics::Dec
//HV::Interpolation::Dec
//HV::CellWalk::Dec

// Whether every ray of this SIMD group / warp still walking waits for a scheme
// sample. Scheme samples (mean value, isoparametric) cost several times a cell
// step; evaluated where they fall, they run masked in every step in which any
// lane of the group needs one (on llvmpipe: 8 lanes, most of them idle). Rays that
// reach their next sample wait there instead while the others walk on, and the
// group evaluates its samples together. Same samples, same order per ray: the
// image does not change, only the schedule.
bool GroupReady(bool pending)
{
#ifdef GL_ARB_shader_group_vote
  return allInvocationsARB(pending);
#else
  return pending;
#endif
}

// Mesa's llvmpipe counts the loop trips of a shader invocation (its SIMD group) in
// all loops together and, after 65535 (LP_MAX_TGSI_LOOP_ITERATIONS), ends every loop
// after its first trip: a walk through many cells of many faces (each mean value
// sample loops over the cell's points, edges and triangles) would then leave cells
// by the wrong faces. The walk loop ends too then, so each of its iterations may
// keep the face where the ray entered its cell; a walk that ends that way, or finds
// the trips spent where it ends, hands the ray on to the next peel from that face
// (hvEntryFS.glsl), with a new count. Whether the trips are spent: two trips of a
// loop the compiler cannot unroll (in_maxSteps >= 16; trips is no induction
// variable) make one then.
bool LoopsSpent()
{
  int trips = 0;
  for (int i = 0; i < in_maxSteps; ++i)
  {
    trips += in_maxSteps > 0 ? 1 : 0;
    if (trips >= 2)
    {
      break;
    }
  }
  return trips < 2;
}

uniform int in_insideMesh; // the brick lies inside the mesh (hv::BoxContact::Inside)
// The eye lies in the brick's cells (in_eyeCellCount > 0): in the brick's first peel
// every ray starts in the cell around the eye that it leaves the eye into (several
// candidates when the eye lies on a face, edge or vertex; the enclosing one first),
// at the face it entered that cell by (behind the eye; SetupBox clips the walk to
// t >= 0), instead of at an entry.
uniform int in_eyeCells[64]; // hv::MaxEyeCells
uniform int in_eyeCellCount;

// The start of this ray in the cells around the eye: the cell, the face the ray
// enters it by at t <= 0 (tIn, bIn), with an exit ahead of the eye; -1 if none
// (the ray leaves the mesh at the eye).
int EyeStart(out int cell, out float tIn, out vec3 bIn)
{
  for (int i = 0; i < in_eyeCellCount; ++i)
  {
    int c = in_eyeCells[i];
    ivec4 header = texelFetch(in_cells, c);
    float tC, tO;
    vec3 bC, bO;
    ivec4 exit4;
    int tri = FindEntry(c, header, 0.0, tC, bC);
    if (tri < 0 || tC > 1e-5 * texelFetch(in_cellValues, c).z ||
      FindExit(tri, c, -1, 0.0, header, tC, tO, bO, exit4) < 0 || !(tO > 0.0))
    {
      continue;
    }
    cell = c;
    tIn = tC;
    bIn = bC;
    return tri;
  }
  return -1;
}

void main()
{
  bool fromEye = in_eyeCellCount > 0;
  int entry = fromEye ? -1 : texelFetch(in_entry, ivec2(gl_FragCoord.xy), 0).x;
  if (entry < 0 && !fromEye)
  {
    discard;
  }
  g_dir = PixelRay();
  SetupRay(in_eye, g_dir);
  vec3 lo, hi;
  SetupBox(lo, hi);

  int tri = entry;
  int cell = -1;
  ivec4 t4;
  float tIn = 0.0;
  vec3 bIn = vec3(1.0 / 3.0);
  if (fromEye)
  {
    tri = EyeStart(cell, tIn, bIn);
    if (tri < 0)
    {
      // Out of the mesh at once: the next peel enters where the ray meets it.
      fragOutput0 = vec4(0.0);
      fragOutput1 = ivec2(floatBitsToInt(0.0), -1);
      return;
    }
    t4 = texelFetch(in_triangles, tri);
  }
  else
  {
    cell = texelFetch(in_triangleCell, tri).x;
    t4 = texelFetch(in_triangles, tri);
    vec3 pa = texelFetch(in_points, t4.x).xyz;
    vec3 pb = texelFetch(in_points, t4.y).xyz;
    vec3 pc = texelFetch(in_points, t4.z).xyz;
    if (!Intersect(pa, pb, pc, tIn, bIn))
    {
      // The rasterizer (fixed-point, snapped) gave this pixel to a triangle its ray
      // just misses (within ~1/256 pixel of an edge). Across the edge the ray passes,
      // it enters by the next boundary triangle, or, past a silhouette edge, misses the
      // mesh there: nothing to draw, and the next peel goes on behind.
      int across = t4.w == HV_NEIGHBOUR_MESH_BOUNDARY ? EntryAcross(tri, t4, bIn, tIn, bIn) : tri;
      if (across < 0)
      {
        fragOutput0 = vec4(0.0);
        fragOutput1 = ivec2(floatBitsToInt(PeelExit(tIn, tIn)), entry);
        return;
      }
      if (across != tri)
      {
        tri = across;
        cell = texelFetch(in_triangleCell, tri).x;
        t4 = texelFetch(in_triangles, tri);
      }
      else
      {
        // Otherwise (near a corner, a cap) aim the ray at the point of the triangle
        // nearest to where it meets the triangle's plane, moved slightly inside, so
        // that the walk starts in the right cell. (Clamping the barycentrics instead
        // moves the ray far along a thin triangle.)
        vec3 q = ClosestOnTriangle(bIn.x * pa + bIn.y * pb + bIn.z * pc, pa, pb, pc);
        q += 1e-4 * ((pa + pb + pc) / 3.0 - q);
        g_dir = normalize(q - in_eye);
        SetupRay(in_eye, g_dir);
        Intersect(pa, pb, pc, tIn, bIn);
        SetupBox(lo, hi);
      }
    }
  }
  float tEntry = fromEye ? 0.0 : tIn;
  if (t4.w == HV_NEIGHBOUR_BOX_CAP)
  {
    // A cap: the ray enters the box inside `cell`. The walk starts where the ray
    // enters that cell, so that its knots (and values) are those the neighbouring
    // brick integrated up to the box; Segment clips the part before the box.
    float tCell;
    vec3 bCell;
    tri = FindEntry(cell, texelFetch(in_cells, cell), tIn, tCell, bCell);
    if (tri < 0)
    {
      // Lost (a grazing ray): nothing to draw from this cap, but the exit must move
      // on (a discard would leave it, and every later peel would find this cap again).
      fragOutput0 = vec4(0.0);
      fragOutput1 = ivec2(floatBitsToInt(PeelExit(tEntry, tEntry)), entry);
      return;
    }
    tIn = tCell;
    bIn = bCell;
    t4 = texelFetch(in_triangles, tri);
  }
  vec2 vIn = FaceValues(tri, cell, bIn);
  // Faces cut by the brick (neighbour -2: the cell beyond is in another brick) are
  // entries but no boundary.
  if (t4.w == HV_NEIGHBOUR_MESH_BOUNDARY && InBox(tIn))
  {
    BoundarySample(TriangleNormal(tri));
  }
  float exitT = tIn;
  bool beyond = false; // past the brick box: nothing more to draw here

  // The walk as a state machine: each iteration either finds the exit of the current
  // cell, or integrates up to the cell's exit and steps to the neighbour, or (when the
  // whole group is ready) evaluates the pending scheme sample; (tIn, vIn) is how far
  // the ray has been integrated.
  ivec4 header = ivec4(0);
  bool haveExit = false, pending = false, interior = false;
  float tOut = tIn, k = 0.0;
  vec2 vOut = vIn;
  int exitTri = -1;
  ivec4 exit4 = ivec4(0);
  int steps = 0;
  int fromCell = -1;
  float cellIn = tIn, fromIn = 0.0; // where the ray entered cell and fromCell
  float ll = in_ll;
  // Where the next peel goes on if this one runs out of loop trips: the face by which
  // the ray entered the current cell, at resumeT, with the colour up to there; in the
  // first cell, this peel's start (a lane may wait there for samples while the others
  // of its group spend the trips).
  int resumeTri = fromEye ? tri : entry;
  float resumeT = tEntry;
  vec4 resumeAcc = vec4(0.0);
  // done: the walk ended itself (else llvmpipe's bound ended this loop, or its own).
  bool spent = false, done = false, stepped = false, capped = false;
  for (int it = 0; it < 4 * in_maxSteps; ++it)
  {
    // Here no loop has been cut short yet (llvmpipe would have ended this one): the
    // cell just entered is where the next peel may go on.
    if (stepped)
    {
      resumeTri = tri;
      resumeT = tIn;
      resumeAcc = g_acc;
      stepped = false;
    }
    if (Opaque())
    {
      done = true;
      break;
    }
    if (steps >= in_maxSteps)
    {
      // The walk-step cap: neighbour links that lead round a cycle of cells (cells
      // that overlap or fold over) would never end the walk. The ray ends here in this
      // brick with the colour it has, and its exit record says so (the cap test).
      capped = true;
      done = true;
      break;
    }
    bool stop = false;
    if (!pending)
    {
      if (!haveExit)
      {
        header = texelFetch(in_cells, cell);
        vec3 bOut;
        exitTri = FindExit(tri, cell, fromCell, fromIn, header, tIn, tOut, bOut, exit4);
        if (exitTri >= 0)
        {
          vOut = FaceValuesAt(exit4, cell, bOut);
          haveExit = true;
#if HV_INTERIOR
          k = floor(tIn / ll) + 1.0;
          // No scheme samples where the point fields are linear (the linear samples
          // are the scheme's there: hvLinearFit.h).
          interior = header.z >= 0 && k * ll < tOut && texelFetch(in_cellValues, cell).w < 0.5;
          if (interior)
          {
            LoadCell(header); // once per cell, not per sample
          }
#endif
        }
      }
      if (!haveExit)
      {
        stop = true; // lost: end this peel here
      }
      else if (interior && k * ll < tOut)
      {
        pending = true;
      }
      else
      {
        Segment(tIn, vIn, tOut, vOut);
        exitT = tOut;
        ++steps;
        int neighbour = exit4.w;
        if (tOut >= g_tb1)
        {
          beyond = true; // past the box (which the ray never re-enters): done here
          stop = true;
        }
        else if (neighbour < 0)
        {
          if (neighbour == HV_NEIGHBOUR_MESH_BOUNDARY && !Opaque() && InBox(tOut))
          {
            BoundarySample(TriangleNormal(exitTri));
          }
          // Once the ray has reached the box, it leaves the box through a cut face
          // (outside the open box, even where float rounding puts tOut before g_tb1)
          // and, in a brick inside the mesh, through mesh boundary (walls on the box).
          // Before the box (a fallback entry in a straddling cell) it may meet the
          // mesh again.
          beyond = tOut >= g_tb0 && (neighbour == HV_NEIGHBOUR_BRICK_CUT ||
                      (neighbour == HV_NEIGHBOUR_MESH_BOUNDARY && in_insideMesh != 0));
          stop = true;
        }
        else
        {
          tri = neighbour;
          fromCell = cell;
          cell = texelFetch(in_triangleCell, tri).x;
          fromIn = cellIn;
          cellIn = tOut;
          tIn = tOut;
          vIn = vOut;
          haveExit = false;
          interior = false;
          stepped = true;
        }
      }
    }
    // Where the walk ends, it is right only if no loop of this iteration was cut short.
    if (stop)
    {
      spent = LoopsSpent();
      done = true;
      break;
    }
#if HV_INTERIOR
    if (GroupReady(pending))
    {
      float t = k * ll;
      vec2 v = InteriorValues(cell, header, g_o + t * g_dir);
      Segment(tIn, vIn, t, v);
      tIn = t;
      vIn = v;
      k += 1.0;
      pending = false;
    }
#endif
  }
  if (spent || !done)
  {
    // Drop what the current cell added (its loops may have been cut short): the next
    // peel walks on from the cell's entry with a new count of trips.
    fragOutput0 = resumeAcc;
    fragOutput1 = ivec2(floatBitsToInt(resumeT), ResumeCode(resumeTri));
    return;
  }
  fragOutput0 = g_acc;
  fragOutput1 = capped ? ivec2(floatBitsToInt(3.0e38), HV_EXIT_STEP_CAPPED)
                       : ivec2(floatBitsToInt(Opaque() || beyond ? 3.0e38 : PeelExit(tEntry, exitT)), entry);
}
