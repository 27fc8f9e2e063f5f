// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// The typed brick set's classification (Filters/Core/hvBrickSet.h, plain C++): values
// read through each brick's input point ids classify as copies of them would (the
// paper's importance terms computed here from copies), the tetrahedral estimate of a
// brick without topology, the redo masks, the budget's prefix rule, the field range,
// and serial and parallel runs agreeing.
#include "hvBrickSet.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace
{
int failures = 0;
void Expect(bool ok, const std::string& what)
{
  std::printf("%s %s\n", ok ? "OK  " : "FAIL", what.c_str());
  failures += ok ? 0 : 1;
}

// An input of 40 points with a scalar and a DOI, and four bricks over overlapping
// subsets of them (as straddling cells share points between bricks): brick 0 has DOI
// 0 everywhere (empty), brick 3 no topology.
struct Fixture
{
  std::vector<double> Scalar, DOI;
  std::vector<std::vector<long long>> Ids;
  hv::BrickSet Set;

  Fixture()
  {
    for (int i = 0; i < 40; ++i)
    {
      this->Scalar.push_back(std::sin(0.37 * i) * 10.0 + (i == 17 ? NAN : 0.0));
      this->DOI.push_back(i < 10 ? 0.0 : std::fmod(0.13 * i, 1.2)); // some above 1
    }
    this->Ids = { { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }, { 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18 },
      { 15, 16, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29 }, { 28, 29, 30, 31, 32, 33, 34, 35, 36 } };
    for (std::size_t b = 0; b < this->Ids.size(); ++b)
    {
      hv::BrickSetEntry e;
      e.NumberOfPoints = static_cast<long long>(this->Ids[b].size());
      e.NumberOfCells = 2 * e.NumberOfPoints;
      e.InputPointIds = { this->Ids[b].data(), e.NumberOfPoints };
      e.HasTopology = b != 3;
      e.Topology = { e.NumberOfCells, e.NumberOfPoints, 3 * e.NumberOfCells, 5 * e.NumberOfCells,
        12 * e.NumberOfCells };
      this->Set.Bricks.push_back(e);
    }
  }

  hv::BrickPointValues Reader(const std::vector<double>& field) const
  {
    return [this, &field](int b, std::vector<double>& v)
    {
      const hv::ArrayView<long long>& ids = this->Set.Bricks[b].InputPointIds;
      v.resize(static_cast<std::size_t>(ids.Size));
      for (long long i = 0; i < ids.Size; ++i)
      {
        v[i] = field[static_cast<std::size_t>(ids[i])];
      }
    };
  }
};

hv::ParallelFor Threads()
{
  return [](long long n, const std::function<void(long long, long long)>& body)
  {
    std::vector<std::thread> threads;
    for (long long b = 0; b < n; ++b)
    {
      threads.emplace_back([&body, b] { body(b, b + 1); });
    }
    for (std::thread& t : threads)
    {
      t.join();
    }
  };
}
}

int main()
{
  Fixture f;
  double range[2];
  hv::BrickFieldRange(f.Set.NumberOfBricks(), f.Reader(f.Scalar), range);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& ids : f.Ids)
  {
    for (long long i : ids)
    {
      if (!std::isnan(f.Scalar[i]))
      {
        lo = std::min(lo, f.Scalar[i]);
        hi = std::max(hi, f.Scalar[i]);
      }
    }
  }
  Expect(
    range[0] == lo && range[1] == hi, "the field range covers the bricks' points, NaN skipped");
  double parallelRange[2];
  hv::BrickFieldRange(f.Set.NumberOfBricks(), f.Reader(f.Scalar), parallelRange, Threads());
  Expect(parallelRange[0] == lo && parallelRange[1] == hi, "the field range in parallel");

  hv::ClassifyOptions options;
  options.Budget = 0;
  options.ScalarRange[0] = range[0];
  options.ScalarRange[1] = range[1];
  hv::BrickClassification c;
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), f.Reader(f.DOI), options, c);

  // The same terms from copies of each brick's values.
  std::vector<hv::BrickStatistics> expected(f.Ids.size());
  bool sameStats = c.Statistics.size() == f.Ids.size();
  for (std::size_t b = 0; b < f.Ids.size(); ++b)
  {
    std::vector<double> s, d;
    for (long long i : f.Ids[b])
    {
      s.push_back(f.Scalar[i]);
      d.push_back(f.DOI[i]);
    }
    hv::DOIStatistics(d.data(), d.size(), options.Bins, expected[b]);
    expected[b].scalarEntropy = hv::ScalarEntropy(s.data(), s.size(), lo, hi, options.Bins);
    sameStats = sameStats && c.Statistics[b].meanDOI == expected[b].meanDOI &&
      c.Statistics[b].maxDOI == expected[b].maxDOI &&
      c.Statistics[b].doiEntropy == expected[b].doiEntropy &&
      c.Statistics[b].scalarEntropy == expected[b].scalarEntropy;
  }
  Expect(sameStats, "statistics read through the input ids equal those of copied values");
  Expect(c.Classes[0] == hv::BrickClass::Empty && c.Classes[1] == hv::BrickClass::Structured,
    "a brick of DOI 0 is empty; with no budget the others are structured");
  Expect(expected[1].meanDOI > 0 && expected[2].meanDOI > 0 && c.ByImportance.size() == 3 &&
      c.ByImportance[0] != 0 && c.ByImportance[1] != 0 && c.ByImportance[2] != 0,
    "the importance order lists the three non-empty bricks");
  bool ordered = true;
  for (std::size_t i = 1; i < c.ByImportance.size(); ++i)
  {
    ordered = ordered &&
      c.Statistics[c.ByImportance[i - 1]].Importance() >=
        c.Statistics[c.ByImportance[i]].Importance();
  }
  Expect(ordered, "the order is by decreasing importance");

  // Bytes: the topology's model, or tetrahedra (4 faces per cell, half shared).
  hv::BrickTopology tet;
  tet.cells = f.Set.Bricks[3].NumberOfCells;
  tet.points = f.Set.Bricks[3].NumberOfPoints;
  tet.faces = 2 * tet.cells;
  tet.cellFaceRefs = 4 * tet.cells;
  tet.faceVertexSlots = 4 * tet.faces;
  Expect(c.Bytes[3] == hv::UnstructuredBytes(tet).Total() &&
      c.Bytes[1] == hv::UnstructuredBytes(f.Set.Bricks[1].Topology).Total(),
    "bytes from the topology, as tetrahedra without one");

  // A budget for exactly the most important brick: a prefix of the order.
  options.Budget = c.Bytes[c.ByImportance[0]];
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), f.Reader(f.DOI), options, c);
  Expect(c.Classes[c.ByImportance[0]] == hv::BrickClass::Unstructured &&
      c.Classes[c.ByImportance[1]] == hv::BrickClass::Structured &&
      c.UnstructuredBytes == options.Budget,
    "the budget makes the most important brick unstructured, the next structured");

  // Redo masks: the terms not marked keep what the classification held.
  hv::BrickClassification kept = c;
  kept.Statistics[2].doiEntropy = 0.123;
  kept.Statistics[2].scalarEntropy = 0.456;
  std::vector<char> redoDOI = { 1, 1, 0, 1 }, redoScalar = { 0, 0, 0, 0 };
  options.RedoDOI = &redoDOI;
  options.RedoScalar = &redoScalar;
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), f.Reader(f.DOI), options, kept);
  Expect(kept.Statistics[2].doiEntropy == 0.123 && kept.Statistics[2].scalarEntropy == 0.456 &&
      kept.Statistics[1].doiEntropy == expected[1].doiEntropy,
    "only the marked terms are recomputed");
  options.RedoDOI = options.RedoScalar = nullptr;

  // No DOI field: every brick is empty.
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), hv::BrickPointValues(), options, c);
  bool allEmpty = true;
  for (hv::BrickClass k : c.Classes)
  {
    allEmpty = allEmpty && k == hv::BrickClass::Empty;
  }
  Expect(allEmpty && c.ByImportance.empty(), "without a DOI every brick is empty");

  // Parallel and serial agree.
  hv::BrickClassification serial, parallel;
  options.Budget = 1 << 20;
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), f.Reader(f.DOI), options, serial);
  options.Parallel = Threads();
  hv::ClassifyBrickSet(f.Set, f.Reader(f.Scalar), f.Reader(f.DOI), options, parallel);
  bool agree = serial.Classes == parallel.Classes && serial.ByImportance == parallel.ByImportance;
  for (std::size_t b = 0; b < serial.Statistics.size(); ++b)
  {
    agree = agree && serial.Statistics[b].Importance() == parallel.Statistics[b].Importance();
  }
  Expect(agree, "a parallel classification equals the serial one");

  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
