// SPDX-License-Identifier: MIT
// The signing options a program on the robot link takes (`--signing-key FILE`,
// `--signing-passphrase-file FILE`) and where its signing clock keeps its state: the key itself
// never leaves planner/link/signing.h's SigningKey (no text, no log line holds it).
#pragma once

#include <QString>
#include <optional>

#include "planner/link/signing.h"

namespace bd {

// The key of a key file (readKeyFile: 64 hex digits, mode 0600) or of a passphrase file (its first
// line, SHA-256 as keyFromPassphrase; refused when others may read it, as a key file is). At most
// one of the two may be given; neither: nullopt (an unsigned link). InputError names the option
// and the file.
std::optional<mav::SigningKey> readSigningOption(const QString& keyFile,
                                                 const QString& passphraseFile);

// The state file of `program`'s signing clock (SigningClock: the timestamp that never goes
// backwards across restarts): $XDG_STATE_HOME/bulldozer/PROGRAM.signing-clock, where
// XDG_STATE_HOME defaults to ~/.local/state. One per program, not per key: a station and a robot
// on one machine must not share it, and a key's own directory may be read-only. The directory is
// made (mode 0700) when missing; a timestamp that never goes back across keys is harmless.
QString signingClockFile(const QString& program);

}  // namespace bd
