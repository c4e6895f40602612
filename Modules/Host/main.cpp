// tumorvis-workstation: the Qt host. Loads the module plugins and shows the main window.
//   --list-modules           print the loaded modules (id, title, file) and exit
//   --sample                 open the sample study (generating it if needed)
//   --study DIR              open a study folder; --transforms DIR uses its transforms
//   --import DIR             import an archive folder of DICOM files (study browser first);
//                            with --screenshot, the study browser is saved instead
//   --screenshot FILE        after loading and the first full render, save the window, exit
//   --module ID              show that module (TumorComparison, IlluminationLab)
#include "MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDialog>
#include <QFileInfo>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

bool set(const char* variable) {
  const char* v = std::getenv(variable);
  return v && *v;
}

/// Without a display Qt's default platform (xcb) aborts inside QApplication's constructor
/// (exit 134), before any option is seen. So the choice is made here, on argv: what needs
/// no window (--help, --version, --list-modules) and --screenshot run on Qt's offscreen
/// platform; anything else is told there is no display.
bool choosePlatform(int argc, char** argv) {
  if (set("DISPLAY") || set("WAYLAND_DISPLAY") || set("QT_QPA_PLATFORM")) return true;
  for (int i = 1; i < argc; ++i)
    for (const char* windowless : {"--help", "-h", "--help-all", "--version", "-v", "--list-modules", "--screenshot"})
      if (!std::strcmp(argv[i], windowless)) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return true;
      }
  std::fprintf(stderr, "tumorvis-workstation: no display (DISPLAY is not set); use --screenshot FILE to render offscreen, "
                       "or set QT_QPA_PLATFORM=offscreen\n");
  return false;
}

} // namespace

int main(int argc, char** argv) {
  if (!choosePlatform(argc, argv)) return 2;
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Tumorvis");
  QApplication::setApplicationName("workstation");
  QApplication::setApplicationVersion(TUMORVIS_VERSION);
  QCommandLineParser parser;
  parser.setApplicationDescription("Tumorvis workstation: compare brain-tumor segmentations of T1, T2 and PET at two time points");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption list("list-modules", "Print the loaded modules and exit.");
  const QCommandLineOption sample("sample", "Open the sample study, generating it if needed.");
  const QCommandLineOption study("study", "Open the study folder DIR.", "DIR");
  const QCommandLineOption transforms("transforms", "Reference-to-series transforms for --study (else: register).", "DIR");
  const QCommandLineOption screenshot("screenshot", "After loading and the first full render, save the window to FILE and exit.", "FILE");
  const QCommandLineOption module("module", "Show the module ID (see --list-modules).", "ID");
  const QCommandLineOption import("import", "Import the DICOM folder DIR (study browser first) and open it.", "DIR");
  parser.addOptions({list, sample, study, transforms, screenshot, module, import});
  parser.process(app);

  QStringList errors;
  const QVector<tv::LoadedModule> modules = tv::loadModules(&errors);
  for (const QString& e : errors) std::fprintf(stderr, "tumorvis-workstation: %s\n", qPrintable(e));
  if (parser.isSet(list)) {
    for (const tv::LoadedModule& m : modules) std::printf("%s\t%s\t%s\n", qPrintable(m.plugin->id()), qPrintable(m.plugin->title()), qPrintable(m.file));
    return modules.isEmpty() ? 1 : 0;
  }
  const bool shot = parser.isSet(screenshot);
  tv::MainWindow window(modules, !shot);
  if (parser.isSet(module) && !window.selectModule(parser.value(module))) {
    std::fprintf(stderr, "tumorvis-workstation: %s: no such module (see --list-modules)\n", qPrintable(parser.value(module)));
    return 2;
  }
  window.show();
  int status = 0;
  auto takeScreenshot = [&] {
    if (tv::ModuleWidget* m = window.currentModule()) m->finishRendering();
    QApplication::processEvents();
    const QString file = parser.value(screenshot);
    if (!window.grab().save(file)) {
      std::fprintf(stderr, "tumorvis-workstation: %s: cannot write the screenshot\n", qPrintable(file));
      status = 2;
    }
    QApplication::exit(status);
  };
  if (shot) {
    QObject::connect(&window, &tv::MainWindow::studyReady, &app, takeScreenshot);
    QObject::connect(&window, &tv::MainWindow::studyFailed, &app, [&](const QString& message) {
      std::fprintf(stderr, "tumorvis-workstation: %s\n", qPrintable(message));
      QApplication::exit(2);
    });
  }
  if (shot && parser.isSet(import))
    QObject::connect(&window, &tv::MainWindow::studyBrowserShown, &app, [&](QDialog* browser) {
      QTimer::singleShot(200, browser, [&, browser] {
        const QString file = parser.value(screenshot);
        if (!browser->grab().save(file)) {
          std::fprintf(stderr, "tumorvis-workstation: %s: cannot write the screenshot\n", qPrintable(file));
          status = 2;
        }
        QApplication::exit(status);
      });
    });
  if (parser.isSet(import)) window.importFolder(QFileInfo(parser.value(import)).absoluteFilePath());
  else if (parser.isSet(study)) window.openStudy(QFileInfo(parser.value(study)).absoluteFilePath(), parser.value(transforms));
  else if (parser.isSet(sample)) window.openSample();
  else if (shot) QTimer::singleShot(0, &app, takeScreenshot);
  const int result = app.exec();
  return status ? status : result;
}
