#pragma once
// Where `ikbench` finds models/, scenarios/ and scripts/: PREFIX/share/ikbench beside an
// installed binary (PREFIX/bin/ikbench), else the source tree it was built from.
#include <filesystem>

namespace ikb::cli {

std::filesystem::path data_dir();

}  // namespace ikb::cli
