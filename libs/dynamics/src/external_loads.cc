#include "motid/dynamics/external_loads.h"

#include <tinyxml.h>

#include <cmath>
#include <string>

#include "motid/core/error.h"
#include "xml_util.h"

namespace motid {

ExternalLoadsSpec ReadExternalLoads(const std::filesystem::path& path) {
  const std::string name = path.string();
  TiXmlDocument doc;
  internal::LoadXml(path, &doc);
  const TiXmlElement* loads = internal::FindDescendant(doc.RootElement(), "ExternalLoads");
  if (!loads) throw Error(name + ": no <ExternalLoads> element");
  ExternalLoadsSpec spec;
  spec.file = path;
  const TiXmlElement* objects = loads->FirstChildElement("objects");
  for (const TiXmlElement* e = objects ? objects->FirstChildElement("ExternalForce") : nullptr; e;
       e = e->NextSiblingElement("ExternalForce")) {
    ExternalForceSpec f;
    f.line = e->Row();
    f.name = e->Attribute("name") ? e->Attribute("name") : "";
    const std::string where =
        name + ":" + std::to_string(f.line) + ": ExternalForce '" + f.name + "'";
    if (const auto v = internal::ChildText(e, "appliesForce"))
      f.applied = internal::ParseXmlBool(*v, where + " <appliesForce>");
    if (const auto v = internal::ChildText(e, "isDisabled"))
      f.applied = !internal::ParseXmlBool(*v, where + " <isDisabled>");
    f.applied_to_body = internal::ChildText(e, "applied_to_body").value_or("");
    if (f.applied_to_body.empty()) throw Error(where + ": no <applied_to_body>");
    if (auto v = internal::ChildText(e, "force_expressed_in_body"); v && !v->empty())
      f.force_expressed_in = *v;
    if (auto v = internal::ChildText(e, "point_expressed_in_body"); v && !v->empty())
      f.point_expressed_in = *v;
    f.force_identifier = internal::ChildText(e, "force_identifier").value_or("");
    f.point_identifier = internal::ChildText(e, "point_identifier").value_or("");
    f.torque_identifier = internal::ChildText(e, "torque_identifier").value_or("");
    if (f.force_identifier.empty() && f.torque_identifier.empty())
      throw Error(where + ": neither <force_identifier> nor <torque_identifier> is given");
    if (f.force_identifier.empty() && !f.point_identifier.empty())
      throw Error(where + ": a <point_identifier> without a <force_identifier>");
    spec.forces.push_back(std::move(f));
  }
  if (const auto v = internal::ChildText(loads, "datafile"); v && !v->empty())
    spec.data_file = path.parent_path() / *v;
  return spec;
}

std::array<int, 3> FindIdentifierColumns(const TimeTable& table, const std::string& identifier,
                                         const std::string& context) {
  std::vector<int> found;
  for (int c = 0; c < table.num_columns(); ++c)
    if (table.labels[static_cast<std::size_t>(c)].rfind(identifier, 0) == 0) found.push_back(c);
  if (found.size() != 3) {
    std::string which;
    for (int c : found)
      which += (which.empty() ? "" : ", ") + table.labels[static_cast<std::size_t>(c)];
    throw Error(context + ": identifier '" + identifier + "' selects " +
                std::to_string(found.size()) + " columns" +
                (which.empty() ? "" : " (" + which + ")") + ", expected 3");
  }
  return {found[0], found[1], found[2]};
}

ExternalLoads::ExternalLoads(const ExternalLoadsSpec& spec, const TimeTable& data,
                             const Model& model, const std::string& data_name) {
  data.CheckConsistent(data_name);
  std::vector<int> columns;  // table columns, in spline-signal order
  auto frame = [&](const std::string& body, const std::string& context) {
    if (body == "ground") return -1;
    const int link = model.FindLink(body);
    if (link < 0) throw Error(context + ": body '" + body + "' is not a link of the model");
    return link;
  };
  for (const ExternalForceSpec& f : spec.forces) {
    if (!f.applied) continue;
    const std::string context =
        spec.file.string() + ":" + std::to_string(f.line) + ": ExternalForce '" + f.name + "'";
    Bound b;
    b.name = f.name;
    b.link = frame(f.applied_to_body, context);
    if (b.link < 0) throw Error(context + ": a load cannot be applied to the ground");
    b.force_frame = frame(f.force_expressed_in, context);
    b.point_frame = frame(f.point_expressed_in, context);
    if (b.force_frame >= 0 || b.point_frame >= 0 || f.point_identifier.empty()) needs_poses_ = true;
    auto add = [&](const std::string& id) {
      const std::array<int, 3> cols = FindIdentifierColumns(data, id, context + " in " + data_name);
      const int first = static_cast<int>(columns.size());
      columns.insert(columns.end(), cols.begin(), cols.end());
      return first;
    };
    if (!f.force_identifier.empty()) b.has_force = true, b.force_col = add(f.force_identifier);
    if (!f.point_identifier.empty()) b.has_point = true, b.point_col = add(f.point_identifier);
    if (!f.torque_identifier.empty()) b.has_torque = true, b.torque_col = add(f.torque_identifier);
    forces_.push_back(b);
  }
  if (forces_.empty()) return;
  MatrixX y(data.num_rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k)
    y.col(static_cast<Eigen::Index>(k)) = data.values.col(columns[k]);
  if (!y.allFinite())
    throw Error(data_name + ": an external-load column holds a missing or non-finite value");
  const int degree = data.num_rows() >= 4 ? 3 : 1;
  spline_ = NaturalSpline(degree, data.time, y);
  first_time_ = data.time[0];
  last_time_ = data.time[data.time.size() - 1];
}

void ExternalLoads::Evaluate(double t, const Data& data, std::vector<ExternalWrench>* out) const {
  out->clear();
  if (forces_.empty()) return;
  VectorX values(spline_.num_signals());
  spline_.Evaluate(t, 0, values);
  for (const Bound& b : forces_) {
    ExternalWrench w;
    w.link = b.link;
    // Force and point both given in the loaded body: a load that moves with it.
    if (b.force_frame == b.link && (b.point_frame == b.link || !b.has_point)) {
      w.in_link_frame = true;
      if (b.has_force) w.force = values.segment<3>(b.force_col);
      if (b.has_point) w.point = values.segment<3>(b.point_col);
      if (b.has_torque) w.moment = values.segment<3>(b.torque_col);
      out->push_back(w);
      continue;
    }
    const Matrix3 R = b.force_frame < 0 ? Matrix3::Identity() : data.pose[b.force_frame].R;
    if (b.has_force) w.force = R * values.segment<3>(b.force_col);
    if (b.has_point) {
      const Vector3 p = values.segment<3>(b.point_col);
      w.point = b.point_frame < 0
                    ? p
                    : Vector3(data.pose[b.point_frame].p + data.pose[b.point_frame].R * p);
    } else {
      w.point = data.pose[b.link].p;  // OpenSim's default: the body origin
    }
    if (b.has_torque) w.moment = R * values.segment<3>(b.torque_col);
    out->push_back(w);
  }
}

}  // namespace motid
