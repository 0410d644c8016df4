// SPDX-License-Identifier: MIT
// Issue #26: after the 4000 x 4000 warehouse the window went on holding about 960 MB on a small map.
// The real planner plans the warehouse (its per-map caches, the Fill dock's record, the canvas's
// images), then map4 is opened and planned: most of what the warehouse took must be given back to
// the system (resident memory, /proc/self/statm), not only freed inside the process.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDockWidget>
#include <QFile>
#include <QTest>
#include <iostream>
#include <memory>
#include <string>

#include "planner/registry/planner_registry.h"
#include "tests/support/build_tree_qt.h"
#include "tests/widgets/test_window.h"
#include "widgets/document/map_document.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/planning/plan_controller.h"

namespace bd {
namespace {

double residentMb() {
  QFile statm(QStringLiteral("/proc/self/statm"));
  if (!statm.open(QIODevice::ReadOnly))
    return -1.0;
  const QList<QByteArray> fields = statm.readAll().split(' ');
  return fields.size() > 1 ? fields[1].toDouble() * 4096.0 / (1024.0 * 1024.0) : -1.0;
}

class MemoryRelease : public test::WindowTest {
 protected:
  std::unique_ptr<MainWindow> makeRealWindow() {
    MainWindow::Options options =
        test::windowOptions(m_prompter, m_dir.filePath(QStringLiteral("recovery")));
    options.plannerFactory = [](const std::string& name) { return makePlanner(name); };
    return std::make_unique<MainWindow>(options);
  }
  static void waitIdle(MainWindow& window) {
    for (int i = 0; i < 1200 && window.planController()->isBusy(); ++i)
      QTest::qWait(50);
    QTest::qWait(1500);  // the result shown, the Fill dock's debounce, the views updated
  }
};

TEST_F(MemoryRelease, GoingBackFromTheWarehouseToASmallMapGivesTheMemoryBack) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizers' allocators keep freed memory in quarantine and ignore malloc_trim: what this
  // measures is glibc's (the Release suite runs it).
  GTEST_SKIP() << "resident memory under a sanitizer's allocator";
#endif
  auto window = makeRealWindow();
  window->resize(1400, 900);
  window->show();
  // The teaching views open, as a class uses them: the Fill dock records and shows every step.
  auto* fill = window->findChild<QDockWidget*>(QStringLiteral("fillDock"));
  ASSERT_NE(fill, nullptr);
  fill->show();
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/map4.yaml")));
  waitIdle(*window);
  const double small = residentMb();
  ASSERT_GT(small, 0.0);
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/warehouse.yaml")));
  waitIdle(*window);
  ASSERT_FALSE(window->planController()->isBusy()) << "the warehouse plan did not finish";
  const double big = residentMb();
  ASSERT_TRUE(window->openFile(test::qSourcePath("maps/map4.yaml")));
  waitIdle(*window);
  QCoreApplication::processEvents();
  const double back = residentMb();
  std::cout << "[ measured ] resident: map4 " << small << " MB, warehouse " << big
            << " MB, map4 again " << back << " MB\n";
  ASSERT_GT(big - small, 200.0) << "the warehouse should take hundreds of MB to plan";
  // What stays: at most a quarter of what the warehouse took.
  EXPECT_LT(back - small, 0.25 * (big - small));
}

}  // namespace
}  // namespace bd
