// Small helpers over TinyXML for OpenSim's setup files.
#pragma once

#include <tinyxml.h>

#include <filesystem>
#include <optional>
#include <string>

namespace motid::internal {

/// Loads `path` into `doc`. @throws motid::Error naming the file and the parser's line.
void LoadXml(const std::filesystem::path& path, TiXmlDocument* doc);

/// `e` itself or its first descendant element named `tag` (depth first), or nullptr.
const TiXmlElement* FindDescendant(const TiXmlElement* e, const char* tag);

/// The trimmed text of the first child element `tag` of `e` ("" if empty), or nullopt if absent.
std::optional<std::string> ChildText(const TiXmlElement* e, const char* tag);

/// "true"/"false" (any case). @throws motid::Error naming `context` otherwise.
bool ParseXmlBool(const std::string& text, const std::string& context);

/// A finite number. @throws motid::Error naming `context` otherwise.
double ParseXmlNumber(const std::string& text, const std::string& context);

}  // namespace motid::internal
