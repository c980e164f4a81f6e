// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDecimateReduction.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>

namespace rbfknn
{
namespace detail
{
namespace
{

/// sum <- the component-wise sum of the tuples of `in` at the support ids.
template <typename ArrayT>
void SumTuples(const ArrayReducer& reducer, ArrayT* in, const Neighbor* support, int count,
  std::vector<double>& sum)
{
  const int components = in->GetNumberOfComponents();
  sum.assign(components, 0.0);
  const auto tuples = vtk::DataArrayTupleRange(in);
  for (int s = 0; s < count; ++s)
  {
    const auto tuple = tuples[reducer.Tuple(support[s])];
    for (int c = 0; c < components; ++c)
    {
      sum[c] += static_cast<double>(tuple[c]);
    }
  }
}

/// Floating-point arrays: the mean in double; the normals re-normalized.
template <typename ArrayT>
class MeanReducer : public ArrayReducer
{
public:
  MeanReducer(ArrayT* in, ArrayT* out, bool normalize)
    : In(in)
    , Out(out)
    , Components(in->GetNumberOfComponents())
    , Normalize(normalize)
  {
  }

  void Reduce(const Neighbor* support, int count, vtkIdType outId) override
  {
    std::vector<double>& sum = this->Sum.Local();
    SumTuples(*this, this->In, support, count, sum);
    auto out = vtk::DataArrayTupleRange(this->Out)[outId];
    if (!this->Normalize)
    {
      for (int c = 0; c < this->Components; ++c)
      {
        out[c] = static_cast<vtk::GetAPIType<ArrayT>>(sum[c] / count);
      }
      return;
    }
    double norm2 = 0.0;
    for (double v : sum)
    {
      norm2 += v * v;
    }
    const double norm = std::sqrt(norm2);
    for (int c = 0; c < this->Components; ++c)
    {
      out[c] = static_cast<vtk::GetAPIType<ArrayT>>(norm > 0.0 ? sum[c] / norm : 0.0);
    }
  }

private:
  ArrayT* In;
  ArrayT* Out;
  int Components;
  bool Normalize;
  vtkSMPThreadLocal<std::vector<double>> Sum;
};

/// Multi-component integer arrays (colours): the mean, rounded half away from zero.
template <typename ArrayT>
class RoundedMeanReducer : public ArrayReducer
{
public:
  RoundedMeanReducer(ArrayT* in, ArrayT* out)
    : In(in)
    , Out(out)
    , Components(in->GetNumberOfComponents())
  {
  }

  void Reduce(const Neighbor* support, int count, vtkIdType outId) override
  {
    std::vector<double>& sum = this->Sum.Local();
    SumTuples(*this, this->In, support, count, sum);
    auto out = vtk::DataArrayTupleRange(this->Out)[outId];
    for (int c = 0; c < this->Components; ++c)
    {
      out[c] = static_cast<vtk::GetAPIType<ArrayT>>(std::round(sum[c] / count));
    }
  }

private:
  ArrayT* In;
  ArrayT* Out;
  int Components;
  vtkSMPThreadLocal<std::vector<double>> Sum;
};

/// Single-component integer arrays (labels): the most frequent value, ties to the
/// smallest.
template <typename ArrayT>
class ModeReducer : public ArrayReducer
{
  using ValueT = vtk::GetAPIType<ArrayT>;

public:
  ModeReducer(ArrayT* in, ArrayT* out)
    : In(in)
    , Out(out)
  {
  }

  void Reduce(const Neighbor* support, int count, vtkIdType outId) override
  {
    std::vector<ValueT>& values = this->Values.Local();
    values.resize(count);
    const auto in = vtk::DataArrayValueRange<1>(this->In);
    for (int s = 0; s < count; ++s)
    {
      values[s] = in[this->Tuple(support[s])];
    }
    std::sort(values.begin(), values.end());
    ValueT best = values[0];
    int bestRun = 0;
    for (int s = 0; s < count;)
    {
      int e = s + 1;
      while (e < count && values[e] == values[s])
      {
        ++e;
      }
      if (e - s > bestRun) // strictly more: an equal run later is a larger value
      {
        bestRun = e - s;
        best = values[s];
      }
      s = e;
    }
    vtk::DataArrayValueRange<1>(this->Out)[outId] = best;
  }

private:
  ArrayT* In;
  ArrayT* Out;
  vtkSMPThreadLocal<std::vector<ValueT>> Values;
};

/// Arrays that are not numeric: the nearest support point's value. The copies are
/// made serially in Finish(), since vtkAbstractArray::SetTuple is not thread-safe
/// for string and variant arrays (it updates their lookup state).
class NearestReducer : public ArrayReducer
{
public:
  NearestReducer(vtkAbstractArray* in, vtkAbstractArray* out)
    : In(in)
    , Out(out)
    , Source(out->GetNumberOfTuples(), -1)
  {
  }
  void Reduce(const Neighbor* support, int, vtkIdType outId) override
  {
    this->Source[outId] = this->Tuple(support[0]);
  }
  void Finish() override
  {
    for (vtkIdType o = 0; o < static_cast<vtkIdType>(this->Source.size()); ++o)
    {
      if (this->Source[o] >= 0)
      {
        this->Out->SetTuple(o, this->Source[o], this->In);
      }
    }
  }

private:
  vtkAbstractArray* In;
  vtkAbstractArray* Out;
  std::vector<vtkIdType> Source;
};

struct MakeReducer
{
  template <typename ArrayT>
  void operator()(
    ArrayT* in, vtkDataArray* out, bool isNormals, std::unique_ptr<ArrayReducer>& reducer) const
  {
    // Decided on the stored type, so that the vtkDataArray fallback (whose API
    // type is double) treats integer arrays as integers too.
    ArrayT* typedOut = static_cast<ArrayT*>(out);
    const int type = in->GetDataType();
    if (type == VTK_FLOAT || type == VTK_DOUBLE)
    {
      reducer.reset(new MeanReducer<ArrayT>(in, typedOut, isNormals));
    }
    else if (in->GetNumberOfComponents() == 1)
    {
      reducer.reset(new ModeReducer<ArrayT>(in, typedOut));
    }
    else
    {
      reducer.reset(new RoundedMeanReducer<ArrayT>(in, typedOut));
    }
  }
};

} // namespace

PointDataReduction::PointDataReduction(vtkPointData* input, vtkPointData* output,
  vtkIdType numberOfOutputPoints, const vtkIdType* inputIds)
{
  for (int a = 0; a < input->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* in = input->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> out;
    out.TakeReference(in->NewInstance());
    out->SetName(in->GetName());
    out->SetNumberOfComponents(in->GetNumberOfComponents());
    out->CopyComponentNames(in);
    out->SetNumberOfTuples(numberOfOutputPoints);
    output->AddArray(out);
    for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
    {
      if (input->GetAbstractAttribute(attribute) == in)
      {
        output->SetAttribute(out, attribute);
      }
    }

    std::unique_ptr<ArrayReducer> reducer;
    vtkDataArray* inData = vtkDataArray::SafeDownCast(in);
    if (inData)
    {
      vtkDataArray* outData = vtkDataArray::SafeDownCast(out);
      const bool isNormals = inData == input->GetNormals();
      MakeReducer make;
      if (!vtkArrayDispatch::Dispatch::Execute(inData, make, outData, isNormals, reducer))
      {
        make(inData, outData, isNormals, reducer);
      }
    }
    else
    {
      reducer.reset(new NearestReducer(in, out));
    }
    reducer->InputIds = inputIds;
    this->Reducers.push_back(std::move(reducer));
  }
}

PointDataReduction::~PointDataReduction() = default;

} // namespace detail
} // namespace rbfknn
