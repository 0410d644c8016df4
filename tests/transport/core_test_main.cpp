// SPDX-License-Identifier: MIT
// The transport tests' main: a QCoreApplication (serial ports, UDP sockets and timers need an event
// loop; no GUI).
#include <gtest/gtest.h>

#include <QCoreApplication>

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("BulldozerStudioTests"));
  QCoreApplication::setApplicationName(QStringLiteral("transport_tests"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
