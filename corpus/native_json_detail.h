// native_json_detail.h — internal: the registry's entry points for each format.
#pragma once

#include <string>

#include "corpus/formats.h"

namespace hdcg::detail {

Example example_from_json(const std::string& path, const std::string& text, const SchemaLibrary& lib);
std::string example_to_json(const Example& ex, const SchemaLibrary& lib);

enum class H2slDialect { Master, Adcg };
Example example_from_h2sl(const std::string& path, const std::string& text, const SchemaLibrary& lib);
std::string example_to_h2sl(const Example& ex, const SchemaLibrary& lib, H2slDialect dialect);
bool looks_like_h2sl_master(const std::string& text);
bool looks_like_h2sl(const std::string& text);
World world_from_h2sl_xml(const std::string& path, const std::string& text);
std::string world_xml(const World& w);

}  // namespace hdcg::detail
