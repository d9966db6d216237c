#pragma once
// SHA-256 of files and byte strings: outputs name the exact inputs they came from.
#include <filesystem>
#include <string>
#include <string_view>

namespace gs {

std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& path);  // throws gs::Error when unreadable

}  // namespace gs
