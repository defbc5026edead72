#include "ViewerLoader.h"

#include "raymarchCommandLine.h"
#include "raymarchVolumeIO.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace
{

/**
 * The reader ReadVolume would make for @p path once the path has passed ReadVolume's checks
 * before reading (CheckVolumeBeforeReading: the header, its size against memory), or null
 * (a path that fails them, MetaImage, unknown).
 */
vtkSmartPointer<vtkAlgorithm> MakeProgressReader(const std::string& path,
  std::string& formatName,
  bool& dicom)
{
  dicom = false;
  if (!CheckVolumeBeforeReading(path).empty())
  {
    return nullptr; // ReadVolume says what is wrong
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    auto reader = vtkSmartPointer<vtkDICOMImageReader>::New();
    reader->SetDirectoryName(path.c_str());
    formatName = "DICOM series";
    dicom = true;
    return reader;
  }
  const std::string name = Lower(fs::path(path).filename().string());
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    auto nifti = vtkSmartPointer<vtkNIFTIImageReader>::New();
    nifti->SetFileName(path.c_str());
    formatName = "NIfTI";
    reader = nifti;
  }
  else if (EndsWith(name, ".vti"))
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    formatName = "VTK XML image";
    reader = xml;
  }
  else if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    auto nrrd = vtkSmartPointer<vtkNrrdReader>::New();
    nrrd->SetFileName(path.c_str());
    formatName = "NRRD";
    reader = nrrd;
  }
  else if (EndsWith(name, ".dcm"))
  {
    auto file = vtkSmartPointer<vtkDICOMImageReader>::New();
    file->SetFileName(path.c_str());
    formatName = "DICOM";
    dicom = true;
    reader = file;
  }
  return reader;
}

/** Counts errors and warnings (an observer also keeps VTK from printing them). */
struct Problems
{
  int Errors = 0;
  int Warnings = 0;
  static void Count(vtkObject*, unsigned long event, void* clientData, void*)
  {
    auto* self = static_cast<Problems*>(clientData);
    (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)++;
  }
};

struct ProgressRelay
{
  const std::function<void(double, const std::string&)>* Callback = nullptr;
  std::string Stage;
  int Events = 0;
  static void Relay(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<ProgressRelay*>(clientData);
    self->Events++;
    if (self->Callback && *self->Callback)
    {
      (*self->Callback)(static_cast<vtkAlgorithm*>(caller)->GetProgress(), self->Stage);
    }
  }
};

/** The image when the reader's output passes ReadVolume's checks, else null. */
vtkSmartPointer<vtkImageData> CheckedOutput(vtkAlgorithm* reader)
{
  vtkImageData* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || output->GetNumberOfPoints() <= 0)
  {
    return nullptr;
  }
  vtkPointData* pointData = output->GetPointData();
  vtkDataArray* scalars = pointData->GetScalars();
  if (!scalars && pointData->GetNumberOfArrays() == 1 && pointData->GetArray(0))
  {
    pointData->SetActiveScalars(pointData->GetArray(0)->GetName());
    scalars = pointData->GetScalars();
  }
  if (!scalars || scalars->GetNumberOfComponents() != 1 ||
    scalars->GetNumberOfTuples() != output->GetNumberOfPoints())
  {
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(output);
  return image;
}

} // namespace

ViewerLoadResult LoadVolume(const std::string& path,
  const std::function<void(double progress, const std::string& stage)>& progress)
{
  ViewerLoadResult result;
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&]() -> ViewerLoadResult
  {
    result.Seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  auto readVolume = [&](const std::string& stage) -> ViewerLoadResult
  {
    if (progress)
    {
      progress(0.0, stage);
    }
    result.Image = ReadVolume(path, result.Error);
    if (progress && result.Image)
    {
      progress(1.0, stage);
    }
    return finish();
  };

  std::string formatName;
  bool dicom = false;
  vtkSmartPointer<vtkAlgorithm> reader = MakeProgressReader(path, formatName, dicom);
  if (!reader)
  {
    // MetaImage, or a path ReadVolume refuses (its message says why).
    const std::string name = fs::path(path).filename().string();
    const std::string lower = Lower(name);
    const bool meta = EndsWith(lower, ".mhd") || EndsWith(lower, ".mha");
    return readVolume(
      "reading " + name + (meta ? " (vtkMetaImageReader reports no progress)" : std::string()));
  }

  Problems problems;
  vtkNew<vtkCallbackCommand> problemCommand;
  problemCommand->SetCallback(&Problems::Count);
  problemCommand->SetClientData(&problems);
  reader->AddObserver(vtkCommand::ErrorEvent, problemCommand);
  reader->AddObserver(vtkCommand::WarningEvent, problemCommand);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, problemCommand);
  vtkOutputWindow* outputWindow = vtkOutputWindow::GetInstance();
  const unsigned long warningTag =
    outputWindow->AddObserver(vtkCommand::WarningEvent, problemCommand);

  ProgressRelay relay;
  relay.Callback = &progress;
  relay.Stage = "reading " + formatName + " " + fs::path(path).filename().string();
  vtkNew<vtkCallbackCommand> progressCommand;
  progressCommand->SetCallback(&ProgressRelay::Relay);
  progressCommand->SetClientData(&relay);
  reader->AddObserver(vtkCommand::ProgressEvent, progressCommand);

  if (progress)
  {
    progress(0.0, relay.Stage);
  }
  reader->Update();
  outputWindow->RemoveObserver(warningTag);
  result.ProgressEvents = relay.Events;
  result.ReportsProgress = relay.Events > 2;

  const bool failed =
    problems.Errors > 0 || (!dicom && problems.Warnings > 0) || reader->GetErrorCode() != 0;
  vtkSmartPointer<vtkImageData> image = failed ? nullptr : CheckedOutput(reader);
  if (!image)
  {
    // ReadVolume has the words for what went wrong.
    const int events = result.ProgressEvents;
    readVolume(relay.Stage);
    result.ProgressEvents = events;
    return finish();
  }
  result.Image = image;
  return finish();
}
