// SPDX-License-Identifier: MIT
// The Debian package as CPack builds it from this build tree: its file list and permissions
// (dpkg-deb -c), its Depends (computed by dpkg-shlibdeps: Debian's real package names, not typed
// by hand), lintian without errors; and the desktop entry, the AppStream metainfo and the MIME
// types validated by their own tools. Skipped when the tools are not installed
// (scripts/install-deps.sh installs them).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <map>
#include <sstream>

#include "planner/map/scenario_io.h"
#include "tests/packaging/package_runner.h"
#include "tests/support/build_tree_qt.h"

namespace bd {
namespace {

using namespace bd::test;

// `dpkg-deb -c` lines: "-rwxr-xr-x root/root   123 2026-12-17 03:00 ./usr/bin/bulldozer".
std::map<std::string, std::string> fileModes(const std::string& listing) {
  std::map<std::string, std::string> modes;
  std::istringstream in(listing);
  std::string mode, owner, size, date, time, path;
  while (in >> mode >> owner >> size >> date >> time >> path) {
    modes[path] = mode + " " + owner;
    std::string rest;
    std::getline(in, rest);  // " -> target" of a link
  }
  return modes;
}

// The one .deb CPack wrote into `dir`.
QString builtPackage(const QString& dir) {
  const QStringList debs = QDir(dir).entryList({"bulldozer-studio_*.deb"}, QDir::Files);
  return debs.size() == 1 ? QDir(dir).filePath(debs.front()) : QString();
}

TEST(DebianPackage, HoldsTheProgramsAndDataWithDependsFromShlibdepsAndPassesLintian) {
#ifndef BULLDOZER_HAS_STUDIO
  GTEST_SKIP() << "bulldozer-studio is not part of this build (BULLDOZER_BUILD_GUI=OFF)";
#endif
  const std::string missing = missingTools({"dpkg-deb", "dpkg-shlibdeps", "lintian"});
  if (!missing.empty())
    GTEST_SKIP() << "not installed: " << missing << " (scripts/install-deps.sh)";
  const ScopedScratchDir scratch("bd_deb");
  const QString out = scratch.qpath();
  const CliRun cpack =
      runWithEnv(test::qPath(test::cpackProgram()),
                 {"--config", test::qPath(test::binaryDir() + "/CPackConfig.cmake"), "-B", out});
  ASSERT_EQ(cpack.exitCode, 0) << cpack.out << cpack.err;
  const QString deb = builtPackage(out);
  ASSERT_FALSE(deb.isEmpty()) << cpack.out;

  // The files, where Debian wants them, owned by root, executables 0755 and data 0644.
  const CliRun list = runWithEnv("dpkg-deb", {"-c", deb});
  ASSERT_EQ(list.exitCode, 0) << list.err;
  const auto modes = fileModes(list.out);
  const std::string exe = "-rwxr-xr-x root/root", data = "-rw-r--r-- root/root";
  for (const char* program : {"bulldozer", "bulldozer-studio", "bulldozer-robot-sim"}) {
    const auto it = modes.find(std::string("./usr/bin/") + program);
    ASSERT_NE(it, modes.end()) << program << " is not in the package:\n" << list.out;
    EXPECT_EQ(it->second, exe) << program;
  }
  const std::string id = kAppId.toStdString();
  for (const std::string& file :
       {std::string("./usr/share/bulldozer-studio/maps/map4.yaml"),
        std::string("./usr/share/bulldozer-studio/maps/map4.pgm"),
        "./usr/share/applications/" + id + ".desktop",
        "./usr/share/metainfo/" + id + ".metainfo.xml",
        std::string("./usr/share/mime/packages/bulldozer-studio.xml"),
        std::string("./usr/share/icons/hicolor/48x48/apps/bulldozer-studio.png"),
        std::string("./usr/share/icons/hicolor/256x256/apps/bulldozer-studio.png"),
        std::string("./usr/share/icons/hicolor/scalable/apps/bulldozer-studio.svg"),
        std::string("./usr/share/doc/bulldozer-studio/copyright"),
        std::string("./usr/share/doc/bulldozer-studio/changelog.Debian.gz")}) {
    const auto it = modes.find(file);
    ASSERT_NE(it, modes.end()) << file << " is not in the package:\n" << list.out;
    EXPECT_EQ(it->second, data) << file;
  }
  for (const auto& [path, mode] : modes) {
    EXPECT_TRUE(startsWith(path, "./usr/")) << path << " lies outside /usr";
    EXPECT_FALSE(contains(path, "/local/")) << path;
  }

  // Depends: package names as dpkg-shlibdeps found them on this system, Qt and OpenCV among them.
  const CliRun depends = runWithEnv("dpkg-deb", {"-f", deb, "Depends"});
  ASSERT_EQ(depends.exitCode, 0) << depends.err;
  const std::string field = trimmed(depends.out);
  const QRegularExpression entry(
      R"(^[a-z0-9][a-z0-9+.-]+( \((>=|=|<=|>>|<<) [0-9A-Za-z.+:~-]+\))?$)");
  for (const QString& alternatives : QString::fromStdString(field).split(", "))
    for (const QString& name : alternatives.split(" | "))
      EXPECT_TRUE(entry.match(name).hasMatch())
          << "malformed Depends entry: " << name.toStdString();
  for (const char* library : {"libc6", "libqt6widgets6", "libqt6core6", "libopencv-core"})
    EXPECT_TRUE(contains(field, library)) << library << " missing from Depends: " << field;

  // lintian: no errors.
  const CliRun lintian = runWithEnv("lintian", {"--tag-display-limit", "0", deb});
  std::istringstream lines(lintian.out);
  for (std::string line; std::getline(lines, line);)
    EXPECT_FALSE(startsWith(line, "E: ")) << line;
  EXPECT_EQ(lintian.exitCode, 0) << lintian.out << lintian.err;  // 1: errors (--fail-on error)
}

TEST(DesktopFiles, DesktopEntryAndMetainfoPassTheirValidators) {
  const std::string missing = missingTools({"desktop-file-validate", "appstreamcli"});
  if (!missing.empty())
    GTEST_SKIP() << "not installed: " << missing << " (scripts/install-deps.sh)";
  const QString resources = test::qSourcePath("resources/");
  const CliRun desktop = runWithEnv("desktop-file-validate", {resources + kAppId + ".desktop"});
  EXPECT_EQ(desktop.exitCode, 0) << desktop.out << desktop.err;
  EXPECT_FALSE(contains(desktop.out + desktop.err, "error")) << desktop.out << desktop.err;
  const CliRun metainfo = runWithEnv(
      "appstreamcli", {"validate", "--no-net", "--no-color", resources + kAppId + ".metainfo.xml"});
  EXPECT_EQ(metainfo.exitCode, 0) << metainfo.out << metainfo.err;
}

// The content type GIO (the file managers' MIME lookup) gives `file`, with the MIME database of
// `dataDir` (then the system's) only.
std::string contentType(const QString& dataDir, const QString& file) {
  const CliRun info =
      runWithEnv("gio", {"info", "-a", "standard::content-type", file},
                 {{"XDG_DATA_HOME", dataDir}, {"XDG_DATA_DIRS", dataDir + ":/usr/share"}});
  const auto at = info.out.find("standard::content-type: ");
  return at == std::string::npos ? info.err : trimmed(info.out.substr(at + 24));
}

TEST(DesktopFiles, MimeTypesNameTheScenarioAndMovingAiFiles) {
  const std::string missing = missingTools({"update-mime-database", "gio"});
  if (!missing.empty())
    GTEST_SKIP() << "not installed: " << missing;
  const ScopedScratchDir scratch("bd_mime");
  const auto& dir = scratch.path();
  const QString data = scratch.qpath();
  ASSERT_TRUE(QDir().mkpath(data + "/mime/packages"));
  ASSERT_TRUE(QFile::copy(test::qSourcePath("resources/bulldozer-studio-mime.xml"),
                          data + "/mime/packages/bulldozer-studio.xml"));
  const CliRun update = runWithEnv("update-mime-database", {"-V", data + "/mime"});
  ASSERT_EQ(update.exitCode, 0) << update.err;
  EXPECT_FALSE(contains(update.err, "rror")) << update.err;
  EXPECT_FALSE(contains(update.err, "arning")) << update.err;

  // A scenario as the application saves it (named as its Save As suggests, or with no .yaml
  // name), the ROS map it names, and a Moving AI map and query list.
  ScenarioFile scenario;
  scenario.map = test::sourcePath("maps/map4.yaml");
  saveScenarioFile((dir / "map4_scenario.yaml").string(), scenario);
  saveScenarioFile((dir / "lesson").string(), scenario);
  std::ofstream(dir / "arena.map") << "type octile\nheight 1\nwidth 2\nmap\n..\n";
  std::ofstream(dir / "arena.map.scen") << "version 1\n";
  EXPECT_EQ(contentType(data, data + "/map4_scenario.yaml"), "application/x-bulldozer-scenario");
  EXPECT_EQ(contentType(data, data + "/lesson"), "application/x-bulldozer-scenario");
  EXPECT_EQ(contentType(data, test::qSourcePath("maps/map4.yaml")), "application/x-yaml");
  EXPECT_EQ(contentType(data, data + "/arena.map"), "application/x-movingai-map");
  EXPECT_EQ(contentType(data, data + "/arena.map.scen"), "application/x-movingai-scenario");
}

}  // namespace
}  // namespace bd
