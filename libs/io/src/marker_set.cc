#include "motid/io/marker_set.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/io/units.h"
#include "text_util.h"

namespace motid {
namespace {

using internal::TextError;

// Error at the position of `node` (yaml-cpp lines are 0-based; a null mark has line -1).
Error At(std::string_view name, const YAML::Node& node, const std::string& path,
         std::string_view message) {
  const YAML::Mark mark = node.Mark();
  return TextError(name, mark.line >= 0 ? mark.line + 1 : 0, path, message);
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

std::string RequireString(std::string_view name, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar() || internal::IsBlank(node.Scalar()))
    throw At(name, node, path, "expected a non-empty string, got " + Describe(node));
  return node.Scalar();
}

double RequireNumber(std::string_view name, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) throw At(name, node, path, "expected a number, got " + Describe(node));
  const std::optional<double> v = internal::ParseDouble(node.Scalar());
  if (!v || !std::isfinite(*v))
    throw At(name, node, path, "expected a finite number, got " + Describe(node));
  return *v;
}

bool RequireBool(std::string_view name, const YAML::Node& node, const std::string& path) {
  if (node.IsScalar()) {
    const std::string v = internal::ToLower(node.Scalar());
    if (v == "true" || v == "yes") return true;
    if (v == "false" || v == "no") return false;
  }
  throw At(name, node, path, "expected true or false, got " + Describe(node));
}

// Calls visit(key, value, key_node) for each entry, rejecting non-string and repeated keys.
template <typename Visit>
void ForEachEntry(std::string_view name, const YAML::Node& map, const std::string& path,
                  Visit visit) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) throw At(name, key, path, "keys must be strings");
    const std::string k = key.Scalar();
    const std::string key_path = path.empty() ? k : path + "." + k;
    if (!seen.insert(k).second) throw At(name, key, key_path, "key given twice");
    visit(k, it->second, key, key_path);
  }
}

Marker ParseMarker(std::string_view name, const YAML::Node& node, const std::string& path,
                   double to_metres) {
  if (!node.IsMap()) throw At(name, node, path, "expected a mapping, got " + Describe(node));
  Marker m;
  bool has_name = false, has_link = false, has_offset = false;
  ForEachEntry(
      name, node, path,
      [&](const std::string& k, const YAML::Node& v, const YAML::Node& key, const std::string& p) {
        if (k == "name") {
          m.name = RequireString(name, v, p);
          has_name = true;
        } else if (k == "link") {
          m.link = RequireString(name, v, p);
          has_link = true;
        } else if (k == "offset") {
          if (!v.IsSequence() || v.size() != 3)
            throw At(name, v, p, "expected a sequence of 3 numbers, got " + Describe(v));
          for (int i = 0; i < 3; ++i)
            m.offset[i] = RequireNumber(name, v[i], p + "[" + std::to_string(i) + "]") * to_metres;
          has_offset = true;
        } else if (k == "weight") {
          m.weight = RequireNumber(name, v, p);
          if (m.weight < 0.0) throw At(name, v, p, "must be >= 0");
        } else if (k == "fixed") {
          m.fixed = RequireBool(name, v, p);
        } else {
          throw At(name, key, p, "unknown key (expected name, link, offset, weight or fixed)");
        }
      });
  if (!has_name) throw At(name, node, path + ".name", "missing");
  if (!has_link) throw At(name, node, path + ".link", "missing");
  if (!has_offset) throw At(name, node, path + ".offset", "missing");
  return m;
}

MarkerSet ParseMarkerSet(std::string_view name, const YAML::Node& root) {
  if (!root.IsMap())
    throw At(name, root, "", "expected a mapping with a 'markers' key, got " + Describe(root));
  LengthUnit units = LengthUnit::kMetre;
  std::optional<YAML::Node> found;
  ForEachEntry(
      name, root, "",
      [&](const std::string& k, const YAML::Node& v, const YAML::Node& key, const std::string& p) {
        if (k == "units") {
          const std::optional<LengthUnit> u =
              v.IsScalar() ? ParseLengthUnit(v.Scalar()) : std::nullopt;
          if (!u) throw At(name, v, p, "expected m, cm or mm, got " + Describe(v));
          units = *u;
        } else if (k == "markers") {
          found.emplace(v);
        } else {
          throw At(name, key, p, "unknown key (expected markers or units)");
        }
      });
  if (!found) throw At(name, root, "markers", "missing");
  const YAML::Node markers = *found;
  if (!markers.IsSequence())
    throw At(name, markers, "markers", "expected a sequence, got " + Describe(markers));
  MarkerSet set;
  std::set<std::string> names;
  const double to_metres = MetresPer(units);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const std::string path = "markers[" + std::to_string(i) + "]";
    Marker m = ParseMarker(name, markers[i], path, to_metres);
    if (!names.insert(m.name).second)
      throw At(name, markers[i], path + ".name", "marker '" + m.name + "' defined twice");
    set.markers.push_back(std::move(m));
  }
  return set;
}

bool IsPlainSafe(const std::string& s) {
  if (s.empty()) return false;
  const unsigned char c0 = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(c0) || c0 == '_')) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c == '.' || c == '-')) return false;
  static const std::set<std::string> kReserved = {"true", "false", "yes",  "no",  "y",  "n",
                                                  "on",   "off",   "null", "nan", "inf"};
  return kReserved.count(internal::ToLower(s)) == 0;
}

std::string Quote(const std::string& s) {
  if (IsPlainSafe(s)) return s;
  std::string q = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      q += buf;
    } else {
      q += static_cast<char>(c);
    }
  }
  return q + "\"";
}

}  // namespace

int MarkerSet::Find(std::string_view name) const {
  for (int i = 0; i < size(); ++i)
    if (markers[i].name == name) return i;
  return -1;
}

MarkerSet ReadMarkerSet(std::istream& in, std::string_view name) {
  const YAML::Node root = [&] {
    try {
      return YAML::Load(in);
    } catch (const YAML::Exception& e) {
      throw TextError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                      "YAML syntax error: " + e.msg);
    }
  }();
  try {
    return ParseMarkerSet(name, root);
  } catch (const YAML::Exception& e) {
    // Structural surprises inside yaml-cpp (e.g. a bad alias) are reported like syntax errors.
    throw TextError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML error: " + e.msg);
  }
}

MarkerSet ReadMarkerSet(const std::filesystem::path& path) {
  std::ifstream in;
  internal::OpenForReading(path, &in);
  return ReadMarkerSet(in, internal::DisplayName(path));
}

std::vector<std::string> MapMarkerLabels(const std::vector<std::string>& labels,
                                         const std::vector<MarkerMapEntry>& map) {
  std::map<std::string, const MarkerMapEntry*> by_label, by_target;
  for (const MarkerMapEntry& e : map) {
    if (const auto [it, added] = by_label.emplace(e.label, &e); !added)
      throw Error(e.where + ": label '" + e.label + "' is mapped twice (also at " +
                  it->second->where + ")");
    if (const auto [it, added] = by_target.emplace(e.marker, &e); !added)
      throw Error(e.where + ": '" + e.label + "' and '" + it->second->label + "' (at " +
                  it->second->where + ") both map to marker '" + e.marker + "'");
  }
  std::vector<std::string> out;
  out.reserve(labels.size());
  std::map<std::string, std::size_t> taken;  // marker name -> index of the label that feeds it
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto it = by_label.find(labels[i]);
    out.push_back(it == by_label.end() ? labels[i] : it->second->marker);
    if (const auto [t, added] = taken.emplace(out.back(), i); !added) {
      const std::string& other = labels[t->second];
      const auto mine = by_label.find(labels[i]), theirs = by_label.find(other);
      if (mine == by_label.end() && theirs == by_label.end())
        throw Error("MapMarkerLabels: label '" + labels[i] + "' appears twice in the data");
      const MarkerMapEntry& e = *(mine != by_label.end() ? mine : theirs)->second;
      throw Error(e.where + ": '" + e.label + "' maps to '" + out.back() +
                  "', which the file also has as label '" +
                  (mine != by_label.end() ? other : labels[i]) +
                  "': two columns would feed one marker");
    }
  }
  return out;
}

std::string MarkerSetToYaml(const MarkerSet& set) {
  std::set<std::string> names;
  std::string out = "# Marker set: offsets in the link frame.\nunits: m\nmarkers:";
  if (set.markers.empty()) out += " []";
  out += "\n";
  for (std::size_t i = 0; i < set.markers.size(); ++i) {
    const Marker& m = set.markers[i];
    const std::string where = "MarkerSetToYaml: marker " + std::to_string(i) + " '" + m.name + "'";
    if (internal::IsBlank(m.name) || internal::IsBlank(m.link))
      throw Error(where + ": empty name or link");
    if (!names.insert(m.name).second) throw Error(where + ": name given twice");
    if (!m.offset.allFinite() || !std::isfinite(m.weight) || m.weight < 0.0)
      throw Error(where + ": offset or weight is not finite, or the weight is negative");
    out += "  - {name: " + Quote(m.name) + ", link: " + Quote(m.link) + ", offset: [" +
           internal::FormatShortest(m.offset.x()) + ", " + internal::FormatShortest(m.offset.y()) +
           ", " + internal::FormatShortest(m.offset.z()) +
           "], weight: " + internal::FormatShortest(m.weight) +
           ", fixed: " + (m.fixed ? "true" : "false") + "}\n";
  }
  return out;
}

void WriteMarkerSet(const std::filesystem::path& path, const MarkerSet& set) {
  WriteFileAtomically(path, MarkerSetToYaml(set));
}

}  // namespace motid
