#include "xml_util.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "motid/core/error.h"

namespace motid::internal {
namespace {

std::string Trim(std::string s) {
  auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), blank));
  s.erase(std::find_if_not(s.rbegin(), s.rend(), blank).base(), s.end());
  return s;
}

}  // namespace

void LoadXml(const std::filesystem::path& path, TiXmlDocument* doc) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(path.string() + ": is a folder, not an XML file");
  if (!std::filesystem::exists(path, ec)) throw Error(path.string() + ": no such file");
  if (!doc->LoadFile(path.string().c_str()))
    throw Error(path.string() + ":" + std::to_string(doc->ErrorRow()) + ": not a valid XML file (" +
                doc->ErrorDesc() + ")");
  if (!doc->RootElement()) throw Error(path.string() + ": the XML document has no element");
}

const TiXmlElement* FindDescendant(const TiXmlElement* e, const char* tag) {
  if (!e) return nullptr;
  if (e->ValueStr() == tag) return e;
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (const TiXmlElement* f = FindDescendant(c, tag)) return f;
  return nullptr;
}

std::optional<std::string> ChildText(const TiXmlElement* e, const char* tag) {
  const TiXmlElement* c = e ? e->FirstChildElement(tag) : nullptr;
  if (!c) return std::nullopt;
  return Trim(c->GetText() ? c->GetText() : "");
}

bool ParseXmlBool(const std::string& text, const std::string& context) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true") return true;
  if (s == "false") return false;
  throw Error(context + ": '" + text + "' is not true or false");
}

double ParseXmlNumber(const std::string& text, const std::string& context) {
  double v = 0.0;
  const std::string t = Trim(text);
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
    throw Error(context + ": '" + text + "' is not a finite number");
  return v;
}

}  // namespace motid::internal
