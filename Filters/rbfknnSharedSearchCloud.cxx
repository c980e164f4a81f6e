// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedSearchCloud.h"

#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkAbstractPointLocator.h"
#include "vtkDoubleArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

namespace rbfknn
{
namespace detail
{

SearchCloud MakeSearchCloud(
  const Coordinates& xyz, vtkAbstractPointLocator* prototype, bool withCodes)
{
  SearchCloud cloud;
  cloud.Sorted = SortedCopy(xyz, withCodes);
  cloud.Unique = CollapseDuplicates(cloud.Sorted.XYZ);
  const vtkIdType n = cloud.NumberOfLocations();
  const vtkIdType pieces = ChunkCount(n, SearchCloud::MinimumPiece);
  LocatorPieces& parts = cloud.Pieces;
  parts.Morton = cloud.Sorted.Morton;
  parts.First.resize(pieces + 1);
  parts.CodeLo.resize(pieces);
  parts.CodeHi.resize(pieces);
  cloud.DataSets.resize(pieces);
  for (vtkIdType p = 0; p < pieces; ++p)
  {
    parts.First[p] = n * p / pieces;
    cloud.Locators.push_back(NewLocatorLike(prototype));
    parts.Locators.push_back(cloud.Locators.back());
  }
  parts.First[pieces] = n;
  if (n == 0)
  {
    return cloud;
  }
  const double* locations = cloud.LocationXYZ();
  // One piece a thread: each locator builds on the thread that takes its piece.
  rbfknn::detail::For(0, pieces, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType p = b; p < e; ++p)
      {
        const vtkIdType first = parts.First[p], last = parts.First[p + 1];
        cloud.DataSets[p] = BuildLocator(cloud.Locators[p], locations + 3 * first, last - first);
        parts.CodeLo[p] = parts.Morton.Code(locations + 3 * first);
        parts.CodeHi[p] = parts.Morton.Code(locations + 3 * (last - 1));
      }
    });
  return cloud;
}

vtkSmartPointer<vtkPolyData> BuildLocator(
  vtkAbstractPointLocator* locator, const double* xyz, vtkIdType n)
{
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  // save = 1: the array references the buffer and never frees (nor writes) it.
  data->SetArray(const_cast<double*>(xyz), 3 * n, 1);
  vtkNew<vtkPoints> points;
  points->SetData(data);
  auto dataSet = vtkSmartPointer<vtkPolyData>::New();
  dataSet->SetPoints(points);
  if (locator)
  {
    locator->SetDataSet(dataSet);
    locator->BuildLocator();
  }
  return dataSet;
}

vtkSmartPointer<vtkAbstractPointLocator> NewLocatorLike(vtkAbstractPointLocator* prototype)
{
  if (!prototype)
  {
    return vtkSmartPointer<vtkKdTreePointLocator>::New();
  }
  vtkSmartPointer<vtkAbstractPointLocator> locator;
  locator.TakeReference(prototype->NewInstance());
  locator->SetAutomatic(prototype->GetAutomatic());
  locator->SetTolerance(prototype->GetTolerance());
  locator->SetMaxLevel(prototype->GetMaxLevel());
  return locator;
}

} // namespace detail
} // namespace rbfknn
