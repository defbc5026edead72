// raymarch-image-compare A.png B.png MIN_PSNR_DB [MIN_COVERAGE]: the project's image metrics
// (vtkRayMarchImageMetrics) of two PNG files of the same size, on one line. Exits 0 when the
// PSNR is at least MIN_PSNR_DB and, when given, at least MIN_COVERAGE of the pixels are not
// black in either image; 1 when a figure misses; 2 when the images cannot be compared.
#include "vtkRayMarchImageMetrics.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 4 && argc != 5)
  {
    std::cerr << "usage: raymarch-image-compare A.png B.png MIN_PSNR_DB [MIN_COVERAGE]\n";
    return 2;
  }
  vtkNew<vtkPNGReader> a;
  vtkNew<vtkPNGReader> b;
  for (auto* reader : { a.Get(), b.Get() })
  {
    const char* path = reader == a.Get() ? argv[1] : argv[2];
    if (!reader->CanReadFile(path))
    {
      std::cerr << "raymarch-image-compare: cannot read " << path << "\n";
      return 2;
    }
    reader->SetFileName(path);
    reader->Update();
  }
  const auto r = vtkRayMarchImageMetrics::Compare(a->GetOutput(), b->GetOutput());
  if (!r.Valid)
  {
    std::cerr << "raymarch-image-compare: " << r.Error << "\n";
    return 2;
  }
  std::cout << argv[1] << " vs " << argv[2] << ": " << vtkRayMarchImageMetrics::Format(r) << "\n";
  const double minPSNR = std::atof(argv[3]);
  const double minCoverage = argc == 5 ? std::atof(argv[4]) : 0.0;
  bool met = true;
  if (!(r.PSNR >= minPSNR))
  {
    std::cout << "MISSED: PSNR " << r.PSNR << " dB < " << minPSNR << " dB\n";
    met = false;
  }
  if (r.Coverage < minCoverage)
  {
    std::cout << "MISSED: coverage " << r.Coverage << " < " << minCoverage << "\n";
    met = false;
  }
  return met ? 0 : 1;
}
