#pragma once
//! \file RuntimeDirectory.h
//! A usable XDG_RUNTIME_DIR before the QApplication exists. Qt (QStandardPaths::RuntimeLocation, asked
//! e.g. by the platform theme at start-up to look for flatpak-info) warns "XDG_RUNTIME_DIR not set" on
//! headless machines, in containers, under su or cron. The programs fix the environment instead: when
//! the variable is unset or names a directory Qt would refuse (missing, not a directory, not ours, not
//! 0700), a private directory is made and XDG_RUNTIME_DIR points to it.

#include <string>

namespace dm {

//! Leaves a usable XDG_RUNTIME_DIR alone; otherwise creates (or reuses) $TMPDIR/deltamatch-runtime-<uid>
//! with mode 0700, owned by the effective user, falling back to a fresh mkdtemp() directory when that
//! name is taken by something else, and sets XDG_RUNTIME_DIR to it. Call before constructing the
//! QApplication. Returns the directory in use (empty if none could be made: Qt then warns as before).
std::string ensureRuntimeDirectory();

//! True when \p path is a directory owned by the effective user with mode 0700, as the XDG base
//! directory specification (and Qt) require of XDG_RUNTIME_DIR.
bool isUsableRuntimeDirectory(const std::string& path);

}  // namespace dm
