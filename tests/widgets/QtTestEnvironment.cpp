// One QApplication for the whole dm_widget_tests binary (tests link GTest::gtest_main, so it is
// created by a global test environment). Offscreen unless the caller chose a platform.

#include <memory>

#include <gtest/gtest.h>
#include <QApplication>
#include <QByteArray>

#include "widgets/RuntimeDirectory.h"

namespace {

class QtTestEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", QByteArray("offscreen"));
    dm::ensureRuntimeDirectory();  // as the programs do: no "XDG_RUNTIME_DIR not set" where none is set
    if (QApplication::instance() == nullptr) m_app = std::make_unique<QApplication>(m_argc, m_argv);
  }
  void TearDown() override { m_app.reset(); }

 private:
  char m_name[16] = "dm_widget_tests";
  char* m_argv[2] = {m_name, nullptr};
  int m_argc = 1;
  std::unique_ptr<QApplication> m_app;
};

// gtest owns and deletes the environment.
[[maybe_unused]] ::testing::Environment* const kQtEnvironment =
    ::testing::AddGlobalTestEnvironment(new QtTestEnvironment);

}  // namespace
