// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "RBFKNNDenoiseProtocol.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

namespace rbfknn
{
namespace denoise
{
namespace
{
/// Uniform and Gaussian draws made here from mt19937_64's bits (whose sequence the
/// standard fixes), not by <random>'s distributions (which each library implements its
/// own way), so a seed gives the same clouds with any compiler.
class Rng
{
public:
  explicit Rng(std::uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; }
  double Gauss()
  {
    if (this->HasSpare)
    {
      this->HasSpare = false;
      return this->Spare;
    }
    const double u = 1.0 - this->Uniform(); // in (0, 1]
    const double v = this->Uniform();
    const double r = std::sqrt(-2.0 * std::log(u));
    this->Spare = r * std::sin(2.0 * M_PI * v);
    this->HasSpare = true;
    return r * std::cos(2.0 * M_PI * v);
  }

private:
  std::mt19937_64 Engine;
  double Spare = 0.0;
  bool HasSpare = false;
};

/// The squared distance from p to the triangle t (9 doubles: a, b, c), by the region of
/// the triangle's plane p projects into (a vertex, an edge or the face).
double PointTriangleDistance2(const double p[3], const double* t)
{
  const double* a = t;
  const double* b = t + 3;
  const double* c = t + 6;
  double ab[3], ac[3], ap[3], bp[3], cp[3];
  for (int k = 0; k < 3; ++k)
  {
    ab[k] = b[k] - a[k];
    ac[k] = c[k] - a[k];
    ap[k] = p[k] - a[k];
    bp[k] = p[k] - b[k];
    cp[k] = p[k] - c[k];
  }
  auto dot = [](const double* u, const double* v)
  { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  // q = a + v ab + w ac is the closest point.
  double v = 0.0, w = 0.0;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (d1 <= 0 && d2 <= 0)
  {
    // vertex a
  }
  else if (d3 >= 0 && d4 <= d3)
  {
    v = 1.0; // vertex b
  }
  else if (d6 >= 0 && d5 <= d6)
  {
    w = 1.0; // vertex c
  }
  else if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    v = d1 / (d1 - d3); // edge ab
  }
  else if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    w = d2 / (d2 - d6); // edge ac
  }
  else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
  {
    w = (d4 - d3) / ((d4 - d3) + (d5 - d6)); // edge bc
    v = 1.0 - w;
  }
  else
  {
    const double denominator = 1.0 / (va + vb + vc); // the face
    v = vb * denominator;
    w = vc * denominator;
  }
  double d = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double e = a[k] + v * ab[k] + w * ac[k] - p[k];
    d += e * e;
  }
  return d;
}

/// The byte size of a PLY scalar type, 0 for an unknown one.
size_t PlyTypeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
    type == "float32")
  {
    return 4;
  }
  return type == "double" || type == "float64" ? 8 : 0;
}

/// The little-endian integer of `size` bytes at p (signed when `sign`).
long long PlyInteger(const unsigned char* p, size_t size, bool sign)
{
  unsigned long long v = 0;
  for (size_t b = 0; b < size; ++b)
  {
    v |= static_cast<unsigned long long>(p[b]) << (8 * b);
  }
  if (sign && size < 8 && (v >> (8 * size - 1)) != 0)
  {
    v |= ~0ULL << (8 * size); // sign extension
  }
  return static_cast<long long>(v);
}

/**
 * The triangle strips of a binary little-endian PLY whose faces are a "tristrips"
 * element (a list of vertex ids, -1 starting a new strip), which vtkPLYReader leaves
 * out: each strip a cell. Null for any other layout: the elements before it must have
 * scalar properties only, so their size is known; every id must be below `points`.
 */
vtkSmartPointer<vtkCellArray> ReadPlyTriStrips(const std::string& path, vtkIdType points)
{
  std::ifstream file(path, std::ios::binary);
  std::string line, word;
  size_t offset = 0; // the bytes of the elements before the strips
  size_t record = 0, count = 0, countSize = 0, indexSize = 0;
  bool little = false, inStrips = false, indexSigned = true;
  while (std::getline(file, line) && line.compare(0, 10, "end_header") != 0)
  {
    std::istringstream words(line);
    words >> word;
    if (word == "format")
    {
      little = line.find("binary_little_endian") != std::string::npos;
    }
    else if (word == "element")
    {
      offset += inStrips || countSize ? 0 : record * count;
      std::string name;
      words >> name >> count;
      record = 0;
      inStrips = name == "tristrips";
      if (!inStrips && countSize)
      {
        break; // an element after the strips: their end is all that matters
      }
    }
    else if (word == "property")
    {
      std::string type, countType, indexType;
      words >> type;
      if (type == "list" && inStrips && words >> countType >> indexType)
      {
        countSize = PlyTypeSize(countType);
        indexSize = PlyTypeSize(indexType);
        indexSigned = indexType[0] != 'u';
      }
      else if (type == "list" || PlyTypeSize(type) == 0)
      {
        return nullptr;
      }
      record += PlyTypeSize(type);
    }
  }
  if (!little || !countSize || !indexSize || !file)
  {
    return nullptr;
  }
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), {});
  auto strips = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> strip;
  for (size_t at = offset, lists = 0; lists < count; ++lists)
  {
    if (at + countSize > bytes.size())
    {
      return nullptr;
    }
    const long long n = PlyInteger(&bytes[at], countSize, false);
    at += countSize;
    if (n < 0 || static_cast<size_t>(n) > (bytes.size() - at) / indexSize)
    {
      return nullptr;
    }
    for (long long i = 0; i <= n; ++i, at += indexSize)
    {
      const long long id = i < n ? PlyInteger(&bytes[at], indexSize, indexSigned) : -1;
      if (id >= points)
      {
        return nullptr;
      }
      if (id >= 0)
      {
        strip.push_back(static_cast<vtkIdType>(id));
        continue;
      }
      if (strip.size() >= 3)
      {
        strips->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
      }
      strip.clear();
    }
    at -= indexSize; // the loop's end marker read nothing
  }
  return strips;
}

/// The triangles of the OBJ or PLY file, without the degenerate ones; false when it
/// cannot be read or has no triangle.
bool ReadTriangles(const std::string& path, std::vector<double>& triangles)
{
  vtkSmartPointer<vtkPolyDataAlgorithm> reader;
  const std::string extension = path.size() > 4 ? path.substr(path.size() - 4) : "";
  if (extension == ".obj" || extension == ".OBJ")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(path.c_str());
    reader = obj;
  }
  else if (extension == ".ply" || extension == ".PLY")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(path.c_str());
    reader = ply;
  }
  else
  {
    return false;
  }
  reader->Update();
  vtkNew<vtkPolyData> input;
  input->ShallowCopy(reader->GetOutput());
  if (input->GetNumberOfCells() == 0 && reader->IsA("vtkPLYReader"))
  {
    if (vtkSmartPointer<vtkCellArray> strips = ReadPlyTriStrips(path, input->GetNumberOfPoints()))
    {
      input->SetStrips(strips);
    }
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(input);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* mesh = triangulate->GetOutput();
  if (!mesh->GetPolys() || mesh->GetNumberOfPolys() == 0)
  {
    return false;
  }
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    iter->GetCurrentCell(size, ids);
    if (size != 3 || ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
    {
      continue;
    }
    double p[9];
    for (int v = 0; v < 3; ++v)
    {
      mesh->GetPoint(ids[v], p + 3 * v);
    }
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p[3 + k] - p[k];
      e2[k] = p[6 + k] - p[k];
    }
    const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                 cz = e1[0] * e2[1] - e1[1] * e2[0];
    if (cx * cx + cy * cy + cz * cz > 0.0)
    {
      triangles.insert(triangles.end(), p, p + 9);
    }
  }
  return !triangles.empty();
}

/// m points uniform by area on the surface.
Cloud UniformSample(const Surface& s, size_t m, Rng& rng)
{
  std::vector<double> cumulative(s.Size());
  double total = 0.0;
  for (size_t t = 0; t < s.Size(); ++t)
  {
    const double* p = &s.Triangles[9 * t];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p[3 + k] - p[k];
      e2[k] = p[6 + k] - p[k];
    }
    total += std::sqrt(std::pow(e1[1] * e2[2] - e1[2] * e2[1], 2) +
      std::pow(e1[2] * e2[0] - e1[0] * e2[2], 2) + std::pow(e1[0] * e2[1] - e1[1] * e2[0], 2));
    cumulative[t] = total;
  }
  Cloud out(3 * m);
  for (size_t i = 0; i < m; ++i)
  {
    const size_t t = std::min<size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), rng.Uniform() * total) -
        cumulative.begin(),
      s.Size() - 1);
    const double r1 = std::sqrt(rng.Uniform()), r2 = rng.Uniform();
    const double b0 = 1.0 - r1, b1 = r1 * (1.0 - r2), b2 = r1 * r2;
    const double* p = &s.Triangles[9 * t];
    for (int k = 0; k < 3; ++k)
    {
      out[3 * i + k] = b0 * p[k] + b1 * p[3 + k] + b2 * p[6 + k];
    }
  }
  return out;
}

/// A max-heap of sample indices by weight whose weights can decrease (it keeps each
/// index's position).
class WeightHeap
{
public:
  explicit WeightHeap(std::vector<double>& weights)
    : W(weights)
    , Heap(weights.size())
    , Position(weights.size())
  {
    for (size_t i = 0; i < this->Heap.size(); ++i)
    {
      this->Heap[i] = static_cast<std::uint32_t>(i);
      this->Position[i] = i;
    }
    for (size_t i = this->Heap.size() / 2; i-- > 0;)
    {
      this->Down(i);
    }
  }
  size_t Size() const { return this->Heap.size(); }
  std::uint32_t Pop()
  {
    const std::uint32_t top = this->Heap[0];
    this->Swap(0, this->Heap.size() - 1);
    this->Heap.pop_back();
    this->Down(0);
    return top;
  }
  /// Lowers index i's weight by `amount` (i still in the heap).
  void Decrease(std::uint32_t i, double amount)
  {
    this->W[i] -= amount;
    this->Down(this->Position[i]);
  }
  const std::vector<std::uint32_t>& Remaining() const { return this->Heap; }

private:
  void Swap(size_t a, size_t b)
  {
    std::swap(this->Heap[a], this->Heap[b]);
    this->Position[this->Heap[a]] = a;
    this->Position[this->Heap[b]] = b;
  }
  void Down(size_t i)
  {
    for (;;)
    {
      size_t largest = i;
      for (size_t c = 2 * i + 1; c <= 2 * i + 2 && c < this->Heap.size(); ++c)
      {
        if (this->W[this->Heap[c]] > this->W[this->Heap[largest]])
        {
          largest = c;
        }
      }
      if (largest == i)
      {
        return;
      }
      this->Swap(i, largest);
      i = largest;
    }
  }
  std::vector<double>& W;
  std::vector<std::uint32_t> Heap;
  std::vector<size_t> Position;
};
} // namespace

std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// FNV-1a of the mesh's file name, so a shape's draws do not depend on its position in
/// the command line.
std::uint64_t NameHash(const std::string& name)
{
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name)
  {
    h = (h ^ c) * 0x100000001b3ULL;
  }
  return h;
}

Surface LoadSurface(const std::string& path)
{
  Surface s;
  s.Name = path.substr(path.find_last_of('/') + 1);
  if (!ReadTriangles(path, s.Triangles))
  {
    s.Triangles.clear();
    return s;
  }
  // Only the vertices of the kept triangles count: an OBJ may list unused ones.
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[3];
  for (int k = 0; k < 3; ++k)
  {
    hi[k] = -VTK_DOUBLE_MAX;
  }
  for (size_t i = 0; i < s.Triangles.size(); ++i)
  {
    lo[i % 3] = std::min(lo[i % 3], s.Triangles[i]);
    hi[i % 3] = std::max(hi[i % 3], s.Triangles[i]);
  }
  double r2 = 0.0;
  for (size_t i = 0; i < s.Triangles.size(); i += 3)
  {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double d = s.Triangles[i + k] - 0.5 * (lo[k] + hi[k]);
      d2 += d * d;
    }
    r2 = std::max(r2, d2);
  }
  const double scale = 1.0 / std::sqrt(r2);
  for (size_t i = 0; i < s.Triangles.size(); ++i)
  {
    s.Triangles[i] = (s.Triangles[i] - 0.5 * (lo[i % 3] + hi[i % 3])) * scale;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.Triangles.size() / 3));
  vtkNew<vtkCellArray> polys;
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(s.Size()); ++t)
  {
    const vtkIdType ids[3] = { 3 * t, 3 * t + 1, 3 * t + 2 };
    for (int v = 0; v < 3; ++v)
    {
      points->SetPoint(ids[v], &s.Triangles[9 * t + 3 * v]);
    }
    polys->InsertNextCell(3, ids);
    const double* p = &s.Triangles[9 * t];
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k)
    {
      e1[k] = p[3 + k] - p[k];
      e2[k] = p[6 + k] - p[k];
    }
    s.Area += 0.5 *
      std::sqrt(std::pow(e1[1] * e2[2] - e1[2] * e2[1], 2) +
        std::pow(e1[2] * e2[0] - e1[0] * e2[2], 2) + std::pow(e1[0] * e2[1] - e1[1] * e2[0], 2));
  }
  s.Mesh = vtkSmartPointer<vtkPolyData>::New();
  s.Mesh->SetPoints(points);
  s.Mesh->SetPolys(polys);
  s.Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  s.Locator->SetDataSet(s.Mesh);
  s.Locator->BuildLocator();
  return s;
}

Cloud PoissonSample(const Surface& s, size_t n, std::uint64_t seed, size_t oversample)
{
  Rng rng(seed);
  const size_t m = oversample * n;
  const Cloud candidates = UniformSample(s, m, rng);
  const Tree tree(candidates);
  const double rMax = std::sqrt(s.Area / (2.0 * std::sqrt(3.0) * static_cast<double>(n)));
  const double dMax = 2.0 * rMax;
  const double dMin = 2.0 * 0.65 * rMax * (1.0 - std::pow(static_cast<double>(n) / m, 1.5));
  auto weight = [&](double d2) { return std::pow(1.0 - std::max(std::sqrt(d2), dMin) / dMax, 8); };
  // The neighbour lists in one array (CSR): counted, then filled.
  std::vector<size_t> start(m + 1, 0);
  std::vector<double> weights(m, 0.0);
  vtkSMPThreadLocal<std::vector<Match>> scratch;
  vtkSMPTools::For(0, static_cast<vtkIdType>(m),
    [&](vtkIdType b, vtkIdType e)
    {
      auto& found = scratch.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        tree.Within(&candidates[3 * i], dMax * dMax, found);
        start[i + 1] = found.size() - 1; // not itself
      }
    });
  for (size_t i = 0; i < m; ++i)
  {
    start[i + 1] += start[i];
  }
  std::vector<std::uint32_t> neighbours(start[m]);
  vtkSMPTools::For(0, static_cast<vtkIdType>(m),
    [&](vtkIdType b, vtkIdType e)
    {
      auto& found = scratch.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        tree.Within(&candidates[3 * i], dMax * dMax, found);
        std::sort(found.begin(), found.end(),
          [](const Match& x, const Match& y) { return x.first < y.first; });
        size_t slot = start[i];
        for (const Match& f : found)
        {
          if (f.first != static_cast<std::uint32_t>(i) && slot < start[i + 1])
          {
            neighbours[slot++] = f.first;
            weights[i] += weight(f.second);
          }
        }
      }
    });
  WeightHeap heap(weights);
  std::vector<char> removed(m, 0);
  while (heap.Size() > n)
  {
    const std::uint32_t i = heap.Pop();
    removed[i] = 1;
    for (size_t j = start[i]; j < start[i + 1]; ++j)
    {
      const std::uint32_t k = neighbours[j];
      if (!removed[k])
      {
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          d2 += std::pow(candidates[3 * i + a] - candidates[3 * k + a], 2);
        }
        heap.Decrease(k, weight(d2));
      }
    }
  }
  std::vector<std::uint32_t> kept = heap.Remaining();
  std::sort(kept.begin(), kept.end());
  Cloud out;
  out.reserve(3 * n);
  for (std::uint32_t i : kept)
  {
    out.insert(out.end(), &candidates[3 * i], &candidates[3 * i] + 3);
  }
  return out;
}

Cloud AddNoise(const Cloud& clean, double sigma, std::uint64_t seed)
{
  Rng rng(seed);
  Cloud noisy(clean);
  for (double& x : noisy)
  {
    x += sigma * rng.Gauss();
  }
  return noisy;
}

double ParallelMean(size_t n, const std::function<double(size_t)>& f)
{
  std::vector<double> values(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        values[i] = f(static_cast<size_t>(i));
      }
    });
  double sum = 0.0;
  for (double v : values)
  {
    sum += v;
  }
  return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

Score Evaluate(const Cloud& out, const Cloud& clean, const Tree& cleanTree, const Surface& s)
{
  Score score;
  const size_t n = out.size() / 3;
  if (n == 0)
  {
    return score;
  }
  const Tree outTree(out);
  auto nearest = [](const Tree& tree, const double* x)
  {
    double d2;
    tree.Nearest(x, d2);
    return d2;
  };
  score.CD = 1e4 *
    (ParallelMean(n, [&](size_t i) { return nearest(cleanTree, &out[3 * i]); }) +
      ParallelMean(clean.size() / 3, [&](size_t i) { return nearest(outTree, &clean[3 * i]); }));
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  const double toMesh = ParallelMean(n,
    [&](size_t i)
    {
      double closest[3], d2;
      vtkIdType cellId;
      int subId;
      s.Locator->FindClosestPoint(&out[3 * i], closest, cells.Local(), cellId, subId, d2);
      return d2;
    });
  // Triangle to points: the point nearest the centroid bounds the distance (ub); any
  // closer point lies within the triangle's radius about its centroid plus ub.
  vtkSMPThreadLocal<std::vector<Match>> scratch;
  const double toPoints = ParallelMean(s.Size(),
    [&](size_t t)
    {
      const double* tri = &s.Triangles[9 * t];
      double c[3], radius2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        c[k] = (tri[k] + tri[3 + k] + tri[6 + k]) / 3.0;
      }
      for (int v = 0; v < 3; ++v)
      {
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          d2 += std::pow(tri[3 * v + k] - c[k], 2);
        }
        radius2 = std::max(radius2, d2);
      }
      double d2;
      const std::uint32_t first = outTree.Nearest(c, d2);
      double best = PointTriangleDistance2(&out[3 * first], tri);
      const double reach = std::sqrt(radius2) + std::sqrt(best);
      auto& found = scratch.Local();
      outTree.Within(c, reach * reach * (1.0 + 1e-12), found);
      for (const Match& f : found)
      {
        best = std::min(best, PointTriangleDistance2(&out[3 * f.first], tri));
      }
      return best;
    });
  score.P2M = 1e4 * (toMesh + toPoints);
  return score;
}
} // namespace denoise
} // namespace rbfknn
