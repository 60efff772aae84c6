#pragma once
#include <string>

namespace tessella::internal {

/// Text for XML and HTML content and attribute values: & < > " ' as entities, and control
/// characters (not allowed in XML 1.0, and a newline in a title would break a drawing's line) as
/// spaces. UTF-8 passes through unchanged.
std::string xml_escape(const std::string& text);

}  // namespace tessella::internal
