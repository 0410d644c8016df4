// SPDX-License-Identifier: MIT
#include "transport/link_signing.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <cerrno>
#include <cstring>
#include <string>

#include "planner/core/input_error.h"

namespace bd {
namespace {

// The passphrase file's first line, refused when anyone but its owner may read or write it.
std::string readPassphraseFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError("--signing-passphrase-file: " + path + ": cannot read it (" +
                     std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || (st.st_mode & 077) != 0) {
    ::close(fd);
    throw InputError("--signing-passphrase-file: " + path +
                     ": not a regular file that only its owner may read (chmod 600 " + path +
                     ")");
  }
  std::string text;
  char chunk[256];
  for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) != 0 && text.size() < 4096;) {
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0)
      break;
    text.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  const std::size_t end = text.find_first_of("\r\n");
  if (end != std::string::npos)
    text.resize(end);
  return text;
}

}  // namespace

std::optional<mav::SigningKey> readSigningOption(const QString& keyFile,
                                                 const QString& passphraseFile) {
  if (!keyFile.isEmpty() && !passphraseFile.isEmpty())
    throw InputError("give at most one of --signing-key and --signing-passphrase-file");
  if (!keyFile.isEmpty())
    return mav::readKeyFile(keyFile.toStdString());  // its errors name the file
  if (passphraseFile.isEmpty())
    return std::nullopt;
  std::string passphrase = readPassphraseFile(passphraseFile.toStdString());
  try {
    mav::SigningKey key = mav::keyFromPassphrase(passphrase);
    std::fill(passphrase.begin(), passphrase.end(), '\0');
    return key;
  } catch (const InputError& e) {
    throw InputError("--signing-passphrase-file: " + passphraseFile.toStdString() + ": " +
                     e.what());
  }
}

QString signingClockFile(const QString& program) {
  QString base = qEnvironmentVariable("XDG_STATE_HOME");
  if (base.isEmpty() || !QDir::isAbsolutePath(base))  // the XDG spec: a relative one is ignored
    base = QDir::homePath() + QStringLiteral("/.local/state");
  const QString dir = base + QStringLiteral("/bulldozer");
  if (!QDir(dir).exists()) {
    QDir().mkpath(dir);
    QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                   QFileDevice::ExeOwner);
  }
  return dir + QLatin1Char('/') + program + QStringLiteral(".signing-clock");
}

}  // namespace bd
