// pqmesh-studio: the pipeline's stages, their options and their results in one window, for
// designing the relative sphere R while watching the lines and umbilics it gives.
//
//   pqmesh-studio [INPUT] [--config SESSION.json] [--script SCRIPT.json]
//
// Documentation/studio.md describes the window, the session file and the script steps.
#include "StudioWindow.h"
#include "Support/LeakCheckExemption.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  using pqmesh::cli::CommandError;
  const char* display = std::getenv("DISPLAY");
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if ((!display || !*display) && (!platform || !*platform))
  {
    // Qt would abort; VTK renders through X only (BUILD-NOTES: no GL context offscreen).
    std::cerr << "pqmesh-studio: no X display (run under xvfb-run -a -s \"-screen 0 1280x1024x24\" "
                 "for scripts)\n";
    return pqmesh::cli::kFailure;
  }
  // In sanitizer builds the GUI thread's allocations are not leak-checked: Qt's D-Bus client
  // (at start-up) and Mesa (with the first paint's GL context) leak there, in libraries built
  // without frame pointers or unloaded before the report, which no suppression can name. The
  // pipeline runs on worker threads (StudioRunner), which stay checked.
  [[maybe_unused]] const pqmesh::IgnoreLeaksInScope guiThreadLeaks;
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("pqmesh-studio");
  QApplication::setApplicationVersion(PQMESH_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription(
    "pqmesh-studio: the pqmesh pipeline in one window (Documentation/studio.md)");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("INPUT", "Input surface (the embedded default surface without one)");
  // Not "--session": QGuiApplication takes -session (X11 session management) from argv.
  const QCommandLineOption session(
    "config", "Start with the options of a session file (what pqmesh run --config reads)", "FILE");
  const QCommandLineOption script("script",
    "Run the steps of a JSON script, then quit with exit code 0 when all succeeded", "FILE");
  parser.addOption(session);
  parser.addOption(script);
  if (!parser.parse(QApplication::arguments()))
  {
    std::cerr << "pqmesh-studio: " << parser.errorText().toStdString() << "\n";
    return pqmesh::cli::kUsage;
  }
  if (parser.isSet("help"))
  {
    std::cout << parser.helpText().toStdString();
    return pqmesh::cli::kSuccess;
  }
  if (parser.isSet("version"))
  {
    std::cout << "pqmesh-studio " << PQMESH_VERSION << "\n";
    return pqmesh::cli::kSuccess;
  }
  if (parser.positionalArguments().size() > 1)
  {
    std::cerr << "pqmesh-studio: one INPUT at most\n";
    return pqmesh::cli::kUsage;
  }

  pqmesh::studio::StudioWindow window;
  try
  {
    if (parser.isSet(session))
    {
      window.LoadSession(parser.value(session).toStdString());
    }
    if (!parser.positionalArguments().empty())
    {
      window.SetSession({ { "input", parser.positionalArguments().front().toStdString() } },
        "the command line", false);
    }
  }
  catch (const CommandError& error)
  {
    std::cerr << "pqmesh-studio: " << error.what() << "\n";
    return error.Code;
  }
  window.resize(1400, 900);
  window.show();
  if (parser.isSet(script))
  {
    const std::string path = parser.value(script).toStdString();
    QTimer::singleShot(0, &window, [&window, path] { window.RunScript(path); });
  }
  else
  {
    QTimer::singleShot(0, &window, [&window] { window.Apply(); });
  }
  return QApplication::exec();
}
