#pragma once
//! \file AtomicFile.h
//! Atomic file replacement without Qt: write a temporary file in the target's folder, then rename it
//! over the target, so that readers see either the old or the new file, never a partial one.

#include <functional>
#include <ostream>
#include <string>

namespace dm {

//! Calls \p writer on a stream to a temporary file next to \p path and renames it to \p path. On any
//! failure (cannot create, write error, exception from \p writer, rename) the temporary file is removed,
//! \p path is left as it was, and std::runtime_error (or the writer's exception) is thrown. A symbolic link
//! is followed (its target is replaced, the link kept); a device, pipe or socket is written straight to.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

}  // namespace dm
