#pragma once
// Write a whole file or nothing: content goes to "<path>.tmp.<pid>" and is renamed over <path>.
#include <filesystem>
#include <string_view>

namespace wp::core {
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
}
