#include "motid/dynamics/inverse_dynamics_setup.h"

#include <sstream>

#include "motid/core/error.h"
#include "xml_util.h"

namespace motid {

InverseDynamicsSetup ReadInverseDynamicsSetup(const std::filesystem::path& path) {
  const std::string name = path.string();
  TiXmlDocument doc;
  internal::LoadXml(path, &doc);
  const TiXmlElement* tool = internal::FindDescendant(doc.RootElement(), "InverseDynamicsTool");
  if (!tool) throw Error(name + ": no <InverseDynamicsTool> element");
  InverseDynamicsSetup s;
  s.file = path;
  s.name = tool->Attribute("name") ? tool->Attribute("name") : "";
  const std::filesystem::path dir = path.parent_path();
  auto where = [&](const char* tag) {
    const TiXmlElement* e = tool->FirstChildElement(tag);
    return name + ":" + std::to_string(e ? e->Row() : tool->Row()) + ": <" + tag + ">";
  };
  auto file = [&](const char* tag, bool required) -> std::filesystem::path {
    const std::optional<std::string> v = internal::ChildText(tool, tag);
    if (!v || v->empty() || *v == "Unassigned") {
      if (required) throw Error(where(tag) + " is missing or empty");
      return {};
    }
    return dir / *v;
  };
  s.model_file = file("model_file", true);
  s.coordinates_file = file("coordinates_file", true);
  s.external_loads_file = file("external_loads_file", false);
  s.results_directory = file("results_directory", false);
  s.output_gen_force_file = internal::ChildText(tool, "output_gen_force_file").value_or("");
  if (const auto v = internal::ChildText(tool, "lowpass_cutoff_frequency_for_coordinates"))
    s.cutoff_hz = internal::ParseXmlNumber(*v, where("lowpass_cutoff_frequency_for_coordinates"));
  if (const auto v = internal::ChildText(tool, "time_range"); v && !v->empty()) {
    std::istringstream in(*v);
    std::string a, b, extra;
    in >> a >> b;
    if (a.empty() || b.empty() || (in >> extra))
      throw Error(where("time_range") + ": '" + *v + "' is not two numbers");
    const double t0 = internal::ParseXmlNumber(a, where("time_range"));
    const double t1 = internal::ParseXmlNumber(b, where("time_range"));
    if (!(t0 <= t1))
      throw Error(where("time_range") + ": the start " + a + " is after the end " + b);
    s.time_range = std::make_pair(t0, t1);
  }
  if (const auto v = internal::ChildText(tool, "coordinates_in_degrees"); v && !v->empty())
    s.coordinates_in_degrees = internal::ParseXmlBool(*v, where("coordinates_in_degrees"));
  if (const auto v = internal::ChildText(tool, "forces_to_exclude")) {
    std::istringstream in(*v);
    for (std::string f; in >> f;) s.forces_to_exclude.push_back(f);
  }
  return s;
}

}  // namespace motid
