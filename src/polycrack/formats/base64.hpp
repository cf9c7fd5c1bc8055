#pragma once
// Base64 encoding (RFC 4648, with '=' padding), as VTK XML uses for inline binary data.
#include <span>
#include <string>

namespace polycrack {

void appendBase64(std::string& out, std::span<const unsigned char> bytes);

}  // namespace polycrack
