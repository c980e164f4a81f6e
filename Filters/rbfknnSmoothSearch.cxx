// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothSearch.h"

namespace rbfknn
{
namespace detail
{

PassSearch::PassSearch(
  const Coordinates& xyz, double radius, int k, vtkAbstractPointLocator* prototype, bool streamed)
{
  if (streamed && SlabCloud::Pays(static_cast<vtkIdType>(xyz.size() / 3)))
  {
    this->Slabs.reset(new SlabCloud(xyz, radius, k, prototype));
  }
  if (!this->Slabs)
  {
    this->Cloud.reset(new SearchCloud(MakeSearchCloud(xyz, prototype)));
    const SearchCloud& cloud = *this->Cloud;
    this->Whole.reset(new NeighborSearch(cloud.Pieces, cloud.LocationXYZ(), cloud.LocationStart(),
      cloud.Sorted.Order.data(), radius, k));
  }
}

PassSearch::~PassSearch() = default;

} // namespace detail
} // namespace rbfknn
