// main() of the widget test binaries: Qt's offscreen platform (no display needed) with a
// private runtime folder, then GoogleTest.
#include "Fixtures/TestFixtures.h"

#include <QApplication>
#include <gtest/gtest.h>

#include <filesystem>

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
    static tv::test::TempFolder runtime; // Qt wants a private runtime folder
    std::filesystem::permissions(runtime.path(), std::filesystem::perms::owner_all);
    qputenv("XDG_RUNTIME_DIR", runtime.path().c_str());
  }
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
