// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothPass.h"

#include "rbfknnSmoothFeatureFit.h"
#include "rbfknnSmoothOutliers.h"
#include "rbfknnSysThreads.h"

#include <algorithm>

namespace rbfknn
{
namespace detail
{

SmoothPass::SmoothPass(
  const PassSearch& search, const PassSettings& settings, double* out, PassResult& result)
  : Input(&search)
  , Sorted(search.Sorted())
  , Settings(settings)
  , Out(out)
  , Counts(result.Counts.data())
  , Outlier(result.Outlier.data())
  , MovedNow(result.MovedNow.data())
  , Statistic(result.Statistic.empty() ? nullptr : result.Statistic.data())
{
}

void SmoothPass::operator()(vtkIdType begin, vtkIdType end)
{
  Scratch& scratch = this->Local.Local();
  this->Input->ForNeighborhoods(begin, end, scratch.Neighbors,
    [&](vtkIdType o, const std::vector<Neighbor>& neighbors)
    { this->Smooth(o, neighbors, scratch); });
}

vtkTypeInt64 SmoothPass::CandidatesExamined()
{
  vtkTypeInt64 total = 0;
  for (const Scratch& scratch : this->Local)
  {
    total += scratch.Neighbors.Examined;
  }
  return total;
}

void SmoothPass::Smooth(vtkIdType o, const std::vector<Neighbor>& neighbors, Scratch& scratch)
{
  const vtkIdType i = this->Input->Order()[o];
  this->PrefetchOutputs(o + 4);
  const double* x = this->Sorted + 3 * o;
  double* y = this->Out + 3 * i;
  this->Counts[i] = static_cast<int>(neighbors.size());
  const OutlierRule& rule = *this->Settings.Outliers;
  if (this->Statistic)
  {
    this->Statistic[i] = rule.Statistic(neighbors);
  }
  const bool outlier = rule.Test(neighbors);
  this->Outlier[i] = outlier ? 1 : 0;
  y[0] = x[0];
  y[1] = x[1];
  y[2] = x[2];
  if (outlier || !this->Settings.Move)
  {
    return;
  }
  if (this->Settings.Tangent)
  {
    double n[3];
    const bool moved =
      this->Settings.Tangent->Move(this->Sorted, neighbors, x, scratch.Tangent, y, n);
    this->MovedNow[i] = moved ? 1 : 0;
    if (this->Settings.Features) // FeaturePreserving: the normals (moves in Pass())
    {
      this->Settings.Features->Fit(o, neighbors, moved ? n : nullptr);
    }
    return;
  }
  this->MovedNow[i] = 1;
  this->Convolve(neighbors, scratch, y);
}

void SmoothPass::Convolve(const std::vector<Neighbor>& neighbors, Scratch& scratch, double* y) const
{
  const int kPrime = static_cast<int>(neighbors.size());
  const RankWeights& w = this->Settings.Kernel->Weights(kPrime, scratch.Weights);
  const int ranked = std::min(kPrime, this->Settings.Kernel->GetNumberOfCells());
  double acc[3] = { 0.0, 0.0, 0.0 };
  for (int j = 0; j < ranked; ++j)
  {
    const double* p = this->Sorted + 3 * neighbors[j].Slot;
    const double wj = w.Rank[j];
    acc[0] += wj * p[0];
    acc[1] += wj * p[1];
    acc[2] += wj * p[2];
  }
  if (w.Padding > 0.0) // the cells beyond k' hold the neighbourhood's mean
  {
    double mean[3] = { 0.0, 0.0, 0.0 };
    for (const auto& nb : neighbors)
    {
      const double* p = this->Sorted + 3 * nb.Slot;
      mean[0] += p[0];
      mean[1] += p[1];
      mean[2] += p[2];
    }
    for (int c = 0; c < 3; ++c)
    {
      acc[c] += w.Padding * (mean[c] / kPrime);
    }
  }
  y[0] = acc[0];
  y[1] = acc[1];
  y[2] = acc[2];
}

void SmoothPass::PrefetchOutputs(vtkIdType o) const
{
  if (o < this->Input->Size())
  {
    const vtkIdType i = this->Input->Order()[o];
    PrefetchWrite(this->Out + 3 * i);
    PrefetchWrite(this->Counts + i);
    PrefetchWrite(this->Outlier + i);
    PrefetchWrite(this->MovedNow + i);
  }
}

void KeepOutliers(
  const PassSearch& search, const FlagArray& outlier, double* out, vtkIdType first, vtkIdType last)
{
  const double* sorted = search.Sorted();
  const vtkIdType* order = search.Order();
  For(first, last, Grain(last - first, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        const vtkIdType i = order[o];
        if (outlier[i])
        {
          std::copy_n(sorted + 3 * o, 3, out + 3 * i);
        }
      }
    });
}

} // namespace detail
} // namespace rbfknn
