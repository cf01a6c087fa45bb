#pragma once
//! \file TextFileCheck.h
//! Refuses binary files (an image, a spreadsheet workbook, a logger's raw dump) before a text reader
//! misreads their bytes as quotes and fields.

#include <string>

namespace dm {

//! Throws dm::RecordError(path, 0, "not a text file …") when the first 64 KiB of \p path hold a NUL or
//! another control byte that text files do not contain (tab, CR, LF and form feed are text). A UTF-16 byte
//! order mark is left to LineReader, which names UTF-16. Throws "cannot open file" when \p path cannot be read.
void checkTextFile(const std::string& path);

}  // namespace dm
