/**
 * @file raymarchCommandLine.h
 * @brief What the command-line example programs (raymarch-render, raymarch-compare,
 * raymarch-viewer) share: exit codes and error types, their main(), value parsing, the X
 * display check, the collector of VTK errors, and reading back and writing the rendered
 * image.
 *
 * Part of the static library raymarch_examples_common.
 */
#ifndef raymarchCommandLine_h
#define raymarchCommandLine_h

#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

class vtkImageData;
class vtkRenderWindow;

///@{
/** Exit codes of the programs (0 is success). */
constexpr int ExitRuntimeError = 1;
constexpr int ExitUsageError = 2;
///@}

///@{
/** The range of an image side in pixels (--size). */
constexpr int MinImageSize = 16;
constexpr int MaxImageSize = 4096;
///@}

/** A bad command line (or scene file): the programs exit with ExitUsageError. */
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/** Anything else that stops a program: it exits with ExitRuntimeError. */
struct RuntimeError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/**
 * A program's main(): @p parse the arguments (a UsageError prints "program: message" and
 * exits with ExitUsageError), print the usage to stdout when the options ask for Help, else
 * @p run them (any other exception prints "program: error: message" and exits with
 * ExitRuntimeError); returns the exit status.
 */
template<typename Parse, typename PrintUsage, typename Run>
int RunProgram(const char* program, Parse parse, PrintUsage printUsage, Run run)
{
  decltype(parse()) options;
  try
  {
    options = parse();
  }
  catch (const UsageError& e)
  {
    std::cerr << program << ": " << e.what() << "\n";
    return ExitUsageError;
  }
  if (options.Help)
  {
    printUsage(std::cout);
    return 0;
  }
  try
  {
    return run(options);
  }
  catch (const std::exception& e)
  {
    std::cerr << program << ": error: " << e.what() << "\n";
    return ExitRuntimeError;
  }
}

/**
 * A whole decimal integer (strtoll): false when @p text is empty, starts with a blank, has
 * trailing characters or overflows.
 */
bool ParseInt(const std::string& text, long long& value);

/**
 * A number (strtod): false when @p text is empty, starts with a blank or has trailing
 * characters. "inf", "nan" and overflows (+-HUGE_VAL) are accepted: callers check the range.
 */
bool ParseDouble(const std::string& text, double& value);

/**
 * One side of a size ("N", or W or H of "WxH") in @p low .. @p high. Throws UsageError
 * naming @p option; when @p text is not a whole number, also the @p whole value and its
 * accepted @p forms (e.g. "WxH or N").
 */
int ParseSide(const std::string& option,
  const std::string& text,
  const std::string& whole,
  int low,
  int high,
  const char* forms);

/** @p value when it is one of @p choices, else throws UsageError listing them. */
std::string CheckChoice(const std::string& option,
  const std::string& value,
  const std::vector<std::string>& choices);

/** @p text without leading and trailing blanks (space, tab, CR, LF). */
std::string Trim(const std::string& text);

/** @p text in lower case (ASCII). */
std::string Lower(std::string text);

/** Whether @p text ends with @p suffix (case matters: Lower() it first for file names). */
bool EndsWith(const std::string& text, const std::string& suffix);

/** "x y z", with the stream's default format. */
std::string Join3(const double v[3]);

/** A size in bytes, whole, and from 1 KiB on also in the largest binary unit that keeps it
 * >= 1: "54000000000000 bytes (49.1 TiB)". */
std::string DescribeBytes(double bytes);

/**
 * With an X11 render window, check that DISPLAY names a display; for a local ":N" display,
 * that its server socket exists (VTK aborts the process when it cannot connect). Throws
 * RuntimeError.
 */
void CheckDisplay(vtkRenderWindow* window);

/**
 * Collects the first VTK error reported while it watches vtkOutputWindow (the errors are
 * still printed). First is its first line that is not VTK's "ERROR: In file, line" line.
 */
class RenderErrors : public vtkCommand
{
public:
  static RenderErrors* New() { return new RenderErrors; }
  vtkTypeMacro(RenderErrors, vtkCommand);
  void Execute(vtkObject*, unsigned long, void* callData) override;

  /** Observe (Start) or stop observing (Stop) vtkOutputWindow's ErrorEvent. */
  void Start();
  void Stop();

  std::string First; // empty while no error came

private:
  unsigned long Tag = 0;
  bool Observing = false;
};

/** The window's back buffer as RGB, as it was last rendered (no new render). */
vtkSmartPointer<vtkImageData> CaptureImage(vtkRenderWindow* window);

/** Write @p image as a PNG; false when the writer failed or left no (or an empty) file. */
bool WritePNG(vtkImageData* image, const std::string& path);

#endif
