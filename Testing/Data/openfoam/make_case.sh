#!/bin/bash
# SPDX-FileCopyrightText: 2026 HybridVolume developers
# SPDX-License-Identifier: BSD-3-Clause
# Regenerates Testing/Data/openfoam/sphere (and sphere_moving, below): a small real OpenFOAM v1912 case (a sphere
# in a box) with the cell kinds of solver meshes: hexahedra, snappyHexMesh's split-hex
# polyhedra at refinement interfaces, prisms of its layers, a cell zone, and the
# transient flow of icoFoam (U, p) with a scalar T carried by it (the scalarTransport
# function object), written at several times.
#   Testing/Data/openfoam/make_case.sh [OUT_DIR]   (default: beside this script)
# HV_FOAM_SCALE=N multiplies the cells of each block edge by N (N^3 the cells: a case for
# the benchmarks only, not committed); HV_FOAM_MOVING=0 skips the moving-mesh case.
# Needs OpenFOAM (Debian 12: apt-get install openfoam); the tests use the committed copy.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/sphere}
scale=${HV_FOAM_SCALE:-1}
work=$(mktemp -d /tmp/hv_foam_case.XXXXXX)
trap 'rm -rf "$work"' EXIT
# OpenFOAM's bashrc looks for helper scripts Debian does not ship: its noise is not ours.
set +eu
source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1
set -eu
start=$(date +%s.%N)
cd "$work"
mkdir -p system constant 0

header() { # class object [location]
  printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n    object %s;\n}\n' "$1" "$2"
}

{ header dictionary blockMeshDict; cat <<D
// 12 x 6 x 6 cells of 0.5 (times HV_FOAM_SCALE) in [-2, 4] x [-1.5, 1.5]^2: the flow along +x.
vertices ((-2 -1.5 -1.5) (4 -1.5 -1.5) (4 1.5 -1.5) (-2 1.5 -1.5)
          (-2 -1.5 1.5) (4 -1.5 1.5) (4 1.5 1.5) (-2 1.5 1.5));
blocks (hex (0 1 2 3 4 5 6 7) ($((12 * scale)) $((6 * scale)) $((6 * scale))) simpleGrading (1 1 1));
boundary
(
    inlet  { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    sides  { type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
D
} > system/blockMeshDict

{ header dictionary snappyHexMeshDict; cat <<'D'
castellatedMesh true;
snap            true;
addLayers       true;
geometry
{
    sphere { type searchableSphere; centre (0 0 0); radius 0.7; }
    wake   { type searchableBox; min (0.5 -0.6 -0.6); max (2.5 0.6 0.6); }
}
castellatedMeshControls
{
    maxLocalCells 2000000; maxGlobalCells 4000000; minRefinementCells 0;
    maxLoadUnbalance 0.1; nCellsBetweenLevels 1; resolveFeatureAngle 30;
    allowFreeStandingZoneFaces true;
    features ();
    refinementSurfaces { sphere { level (1 2); patchInfo { type wall; } } }
    refinementRegions  { wake { mode inside; levels ((1e15 1)); } }
    locationInMesh (-1.9 -1.4 -1.4);
}
snapControls
{
    nSmoothPatch 3; tolerance 2.0; nSolveIter 30; nRelaxIter 5;
    nFeatureSnapIter 10; implicitFeatureSnap false; explicitFeatureSnap false;
}
addLayersControls
{
    relativeSizes true;
    layers { sphere { nSurfaceLayers 2; } }
    expansionRatio 1.2; finalLayerThickness 0.4; minThickness 0.1;
    nGrow 0; featureAngle 130; slipFeatureAngle 30; nRelaxIter 3;
    nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10;
    maxFaceThicknessRatio 0.5; maxThicknessToMedialRatio 0.3; minMedialAxisAngle 90;
    nBufferCellsNoExtrude 0; nLayerIter 50;
}
meshQualityControls
{
    maxNonOrtho 65; maxBoundarySkewness 20; maxInternalSkewness 4; maxConcave 80;
    minVol 1e-13; minTetQuality 1e-15; minArea -1; minTwist 0.02; minDeterminant 0.001;
    minFaceWeight 0.05; minVolRatio 0.01; minTriangleTwist -1; nSmoothScale 4;
    errorReduction 0.75; relaxed { maxNonOrtho 75; }
}
mergeTolerance 1e-6;
D
} > system/snappyHexMeshDict

# A cell zone (the reader lists zones as blocks of their own).
{ header dictionary topoSetDict; cat <<'D'
actions
(
    { name wakeZone; type cellZoneSet; action new; source boxToCell; box (0.5 -0.6 -0.6) (2.5 0.6 0.6); }
);
D
} > system/topoSetDict

# Written every 0.8; the committed copy keeps 0, 0.8 and 2.4 (uneven steps, as real
# output often has: the tests check the at-or-before rule between them).
{ header dictionary controlDict; cat <<'D'
application     icoFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         2.4;
deltaT          0.02;
writeControl    timeStep;
writeInterval   40;
writeFormat     ascii;
writePrecision  6;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
functions
{
    T { type scalarTransport; libs (solverFunctionObjects); field T; D 0.01; }
}
D
} > system/controlDict

{ header dictionary fvSchemes; cat <<'D'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div(phi,T) Gauss linearUpwind grad(T); }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
D
} > system/fvSchemes

{ header dictionary fvSolution; cat <<'D'
solvers
{
    p     { solver GAMG; smoother DIC; tolerance 1e-06; relTol 0.05; }
    pFinal { $p; relTol 0; }
    "(U|T)" { solver PBiCGStab; preconditioner DILU; tolerance 1e-06; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 1; pRefCell 0; pRefValue 0; }
D
} > system/fvSolution

{ header dictionary transportProperties; echo "nu [0 2 -1 0 0 0 0] 0.01;"; } > constant/transportProperties

# Initial fields without $macros or #include (the reader drops those at time 0).
field() { # class object dimensions internal inlet outlet sides sphere
  header "$1" "$2"
  printf 'dimensions %s;\ninternalField uniform %s;\nboundaryField\n{\n' "$3" "$4"
  printf '    inlet { %s }\n    outlet { %s }\n    sides { %s }\n    sphere { %s }\n}\n' "$5" "$6" "$7" "$8"
}
field volVectorField U "[0 1 -1 0 0 0 0]" "(1 0 0)" "type fixedValue; value uniform (1 0 0);" \
  "type zeroGradient;" "type slip;" "type noSlip;" > 0/U
field volScalarField p "[0 2 -2 0 0 0 0]" "0" "type zeroGradient;" "type fixedValue; value uniform 0;" \
  "type zeroGradient;" "type zeroGradient;" > 0/p
# T enters through the inlet: a front that wraps around the sphere.
field volScalarField T "[0 0 0 1 0 0 0]" "0" \
  "type fixedValue; value uniform 1;" "type zeroGradient;" "type zeroGradient;" \
  "type zeroGradient;" > 0/T

run() { echo "== $*"; "$@" > "log.$1" 2>&1 || { tail -20 "log.$1"; exit 1; }; }
run blockMesh
run snappyHexMesh -overwrite
run topoSet
run icoFoam
run checkMesh
grep -E "cells:|hexahedra|prisms|polyhedra|tet wedges|wedges" log.checkMesh | head -12

# The committed copy: the mesh, the volume fields at 0, 0.8 and 2.4, the dictionaries;
# no logs, no phi, no uniform/, no sets, no processor*/.
rm -rf "$out"
mkdir -p "$out/constant"
cp -r system "$out/"
cp -r constant/polyMesh constant/transportProperties "$out/constant/"
rm -rf "$out"/constant/polyMesh/{cellLevel,pointLevel,level0Edge,surfaceIndex,sets,*.gz}
for t in 0 0.8 2.4; do
  mkdir -p "$out/$t"
  for f in T U p; do
    [ -f "$t/$f" ] && cp "$t/$f" "$out/$t/"
  done
done
touch "$out/sphere.foam"

# The moving-mesh case (sphere_moving): the same mesh, the sphere oscillating across the
# flow (displacementLaplacian motion: every point moves at every step), pimpleFoam with
# the same T, written at 0.3 and 0.6.
moving_out=${out}_moving
if [ "${HV_FOAM_MOVING:-1}" != 0 ]; then
mkdir -p "$work/moving" && cd "$work/moving"
mkdir -p system constant 0
cp -r "$work/constant/polyMesh" constant/
cp "$work/0/T" 0/
sed 's/noSlip;/movingWallVelocity; value uniform (0 0 0);/' "$work/0/U" > 0/U
cp "$work/0/p" 0/
{ header pointVectorField pointDisplacement; cat <<'D'
dimensions [0 1 0 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet  { type fixedValue; value uniform (0 0 0); }
    outlet { type fixedValue; value uniform (0 0 0); }
    sides  { type fixedValue; value uniform (0 0 0); }
    sphere { type oscillatingDisplacement; amplitude (0 0.25 0); omega 2.6; value uniform (0 0 0); }
}
D
} > 0/pointDisplacement
{ header dictionary dynamicMeshDict; cat <<'D'
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    (fvMotionSolvers);
solver              displacementLaplacian;
displacementLaplacianCoeffs { diffusivity inverseDistance (sphere); }
D
} > constant/dynamicMeshDict
{ header dictionary transportProperties; printf 'transportModel Newtonian;\nnu [0 2 -1 0 0 0 0] 0.01;\n'; } \
  > constant/transportProperties
{ header dictionary turbulenceProperties; echo "simulationType laminar;"; } > constant/turbulenceProperties
sed -e 's/icoFoam/pimpleFoam/' -e 's/^endTime .*/endTime         0.6;/' -e 's/^writeInterval .*/writeInterval   15;/' \
  "$work/system/controlDict" > system/controlDict
{ header dictionary fvSchemes; cat <<'D'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div(phi,T) Gauss linearUpwind grad(T);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
D
} > system/fvSchemes
{ header dictionary fvSolution; cat <<'D'
solvers
{
    p      { solver GAMG; smoother DIC; tolerance 1e-06; relTol 0.05; }
    pFinal { $p; relTol 0; }
    pcorr  { $pFinal; }
    "(U|T)(Final)?" { solver PBiCGStab; preconditioner DILU; tolerance 1e-06; relTol 0; }
    "cellDisplacement(Final)?" { solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; correctPhi no; pRefCell 0; pRefValue 0; }
D
} > system/fvSolution
run pimpleFoam
rm -rf "$moving_out"
mkdir -p "$moving_out/constant"
cp -r system "$moving_out/"
cp -r constant/polyMesh constant/dynamicMeshDict constant/transportProperties constant/turbulenceProperties \
  "$moving_out/constant/"
for t in 0 0.3 0.6; do
  mkdir -p "$moving_out/$t"
  for f in T U p pointDisplacement; do
    [ -f "$t/$f" ] && cp "$t/$f" "$moving_out/$t/"
  done
  # The moved points of the step (the reader reads TIME/polyMesh/points where present).
  [ -f "$t/polyMesh/points" ] && mkdir -p "$moving_out/$t/polyMesh" && cp "$t/polyMesh/points" "$moving_out/$t/polyMesh/"
done
touch "$moving_out/sphere_moving.foam"
cd "$work"
fi

end=$(date +%s.%N)
awk -v a="$start" -v b="$end" -v o="$out" 'BEGIN { printf "case written to %s in %.1f s\n", o, b - a }'
du -sh "$out"
if [ -d "$moving_out" ]; then du -sh "$moving_out"; fi
