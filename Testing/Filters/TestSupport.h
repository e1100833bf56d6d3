/**
 * @file TestSupport.h
 * @brief Small helpers for the C++ VTK tests: a failing check prints where and returns 1.
 */
#pragma once

#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <functional>
#include <iostream>
#include <string>

#define SVX_CHECK(condition)                                                                                           \
  do                                                                                                                   \
  {                                                                                                                    \
    if (!(condition))                                                                                                  \
    {                                                                                                                  \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";                                  \
      return 1;                                                                                                        \
    }                                                                                                                  \
  } while (false)

namespace svxtest
{

/// An unsigned-char image of the given dimensions with values f(i, j, k).
inline vtkSmartPointer<vtkImageData> makeImage(int nx, int ny, int nz, const std::function<int(int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName("values");
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        values->SetValue(id++, static_cast<unsigned char>(f(i, j, k)));
  image->GetPointData()->SetScalars(values);
  return image;
}

/// Counts ErrorEvents of an object, so that tests can expect a clear failure.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  int Count = 0;
  std::string Last;
};

} // namespace svxtest
