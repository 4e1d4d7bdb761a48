#include "motid/model/osim_ik_setup.h"

#include <tinyxml.h>

#include <fstream>
#include <sstream>

#include "motid/core/error.h"
#include "osim_internal.h"

namespace motid {

OsimIkSetup ReadOsimIkSetup(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  TiXmlDocument doc;
  doc.Parse(ss.str().c_str());
  const internal::OsimDocument d{path.string()};
  if (doc.Error())
    throw Error(d.file + ":" + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  const TiXmlElement* tool = root ? root->FirstChildElement("InverseKinematicsTool") : nullptr;
  if (tool == nullptr) throw Error(d.file + ": no <InverseKinematicsTool>");
  OsimIkSetup s;
  s.model_file = d.Text(tool, "model_file", "");
  s.marker_file = d.Text(tool, "marker_file", "");
  s.coordinate_file = d.Text(tool, "coordinate_file", "");
  s.output_motion_file = d.Text(tool, "output_motion_file", "");
  s.accuracy = d.Number(tool, "accuracy", 1e-5);
  const std::vector<double> t = d.Numbers(tool, "time_range", -1);
  if (t.size() == 2) s.start_time = t[0], s.end_time = t[1];
  const TiXmlElement* set = tool->FirstChildElement("IKTaskSet");
  const TiXmlElement* objects = set ? set->FirstChildElement("objects") : nullptr;
  if (objects == nullptr) return s;
  for (const TiXmlElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string type = e->Value();
    const std::string name = d.Attr(e, "name");
    if (type == "IKMarkerTask") {
      s.marker_tasks.push_back(
          {name, d.Bool(e, "apply") || !e->FirstChildElement("apply"), d.Number(e, "weight", 1.0)});
    } else if (type == "IKCoordinateTask") {
      OsimIkCoordinateTask c;
      c.name = name;
      c.apply = d.Bool(e, "apply") || !e->FirstChildElement("apply");
      c.weight = d.Number(e, "weight", 1.0);
      c.value_type = d.Text(e, "value_type", "default_value");
      c.value = d.Number(e, "value", 0.0);
      if (c.value_type != "default_value" && c.value_type != "manual_value" &&
          c.value_type != "from_file")
        throw Error(d.At(e) + ": unknown value_type '" + c.value_type + "'");
      s.coordinate_tasks.push_back(c);
    } else {
      throw Error(d.At(e) + ": unknown IK task type '" + type + "'");
    }
    if (!(s.marker_tasks.empty() || s.marker_tasks.back().weight >= 0.0) ||
        !(s.coordinate_tasks.empty() || s.coordinate_tasks.back().weight >= 0.0))
      throw Error(d.At(e) + ": negative weight");
  }
  return s;
}

}  // namespace motid
