#pragma once
//! \file TextFingerprint.h
//! A short fingerprint of a text, to tell whether two copies of it are the same (not a security hash).

#include <string>
#include <string_view>

namespace dm {

//! "fnv1a64:" and the 16 lower-case hex digits of the 64-bit FNV-1a hash of \p text's bytes.
[[nodiscard]] std::string textFingerprint(std::string_view text);

}  // namespace dm
