// File → Open on an ordinary (generic) CSV: the error names the file and line 1 as before, and points to
// File → Import CSV/ASCII… (the hint is composed once, in core's RecordReader); nothing is opened.

#include <gtest/gtest.h>

#include "GuiFixture.h"
#include "ProjectController.h"

namespace {

using dm::test::GuiFixture;

class OpenGenericCsv : public GuiFixture {};

TEST_F(OpenGenericCsv, ErrorNamesFileAndLineAndPointsToTheImport) {
  const QString path = source("tests/data/import/semicolon_kN_g.csv");
  QString error;
  EXPECT_FALSE(m_window->openFile(path, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("File: ") + path)) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("Line: 1"))) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("missing header line '# deltamatch-record 1'"))) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("File \u2192 Import CSV/ASCII"))) << error.toStdString();
  EXPECT_TRUE(m_window->projects()->project().blows.empty());
}

}  // namespace
