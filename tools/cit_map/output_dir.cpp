// SPDX-License-Identifier: GPL-3.0-or-later
//
// cit_map outputs: the output directory (see output_dir.h).

#include "output_dir.h"

#include <fstream>
#include <system_error>

namespace cit_map {

namespace fs = std::filesystem;

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if(fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool eq = fs::equivalent(a, b, ec);
    if(!ec)
      return eq;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return ca.lexically_normal() == cb.lexically_normal();
}

std::string prepare_output_dir(const fs::path& dir,
                               const std::vector<std::string>& outputs,
                               const std::vector<std::string>& inputs) {
  for(const std::string& in : inputs)
    if(same_file(dir, in))
      return "output directory '" + dir.string() + "' is the input file '" + in +
             "' (choose another --out)";
  std::error_code ec;
  if(fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return "output directory '" + dir.string() + "' exists and is not a directory";
  for(const std::string& name : outputs)
    for(const std::string& in : inputs)
      if(same_file(dir / name, in))
        return "writing '" + (dir / name).string() + "' would overwrite the input file '" + in +
               "' (choose another --out)";
  fs::create_directories(dir, ec);
  if(ec)
    return "cannot create output directory '" + dir.string() + "': " + ec.message();
  return std::string();
}

bool write_text_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.flush();
  return bool(out);
}

} // namespace cit_map
