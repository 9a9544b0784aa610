// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map outputs: the output directory, checked against the inputs before anything is written,
// and the writing of a whole text file.
#ifndef CIT_MAP_OUTPUT_DIR_H
#define CIT_MAP_OUTPUT_DIR_H

#include <filesystem>
#include <string>
#include <vector>

namespace cit_map {

// whether `a` and `b` name the same file (or would, once created)
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// Checks that `outputs` can be written into `dir` without touching an input, and creates `dir`.
// Returns an error message or an empty string.
std::string prepare_output_dir(const std::filesystem::path& dir,
                               const std::vector<std::string>& outputs,
                               const std::vector<std::string>& inputs);

bool write_text_file(const std::filesystem::path& path, const std::string& text);

} // namespace cit_map

#endif // CIT_MAP_OUTPUT_DIR_H
