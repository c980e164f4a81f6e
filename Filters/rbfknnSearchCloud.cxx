// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSearchCloud.h"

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
  cloud.Locator = NewLocatorLike(prototype);
  if (!xyz.empty())
  {
    cloud.DataSet =
      BuildLocator(cloud.Locator, cloud.Unique.Empty() ? cloud.Sorted.XYZ : cloud.Unique.XYZ);
  }
  return cloud;
}

vtkSmartPointer<vtkPolyData> BuildLocator(vtkAbstractPointLocator* locator, Coordinates& xyz)
{
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  // save = 1: the array references the buffer and never frees it.
  data->SetArray(xyz.data(), static_cast<vtkIdType>(xyz.size()), 1);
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
