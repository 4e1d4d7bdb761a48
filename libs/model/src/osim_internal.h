// Element access with file/line messages for the .osim reader (private to motid_model).
#pragma once

#include <string>
#include <vector>

#include "motid/model/coupled_joint.h"
#include "motid/spatial/types.h"

class TiXmlElement;

namespace motid::internal {

struct OsimDocument {
  std::string file;  ///< display name in messages

  /// "file:line: <Element> 'name'".
  std::string At(const TiXmlElement* e) const;
  const TiXmlElement* Child(const TiXmlElement* e, const char* name) const;
  std::string Attr(const TiXmlElement* e, const char* name) const;
  /// Trimmed text of child `name`, `fallback` if absent.
  std::string Text(const TiXmlElement* e, const char* name, const std::string& fallback) const;
  /// Numbers of child `name`; `expected` >= 0 demands that many (and the child), -1 any.
  std::vector<double> Numbers(const TiXmlElement* e, const char* name, int expected) const;
  double Number(const TiXmlElement* e, const char* name, double fallback) const;
  bool Bool(const TiXmlElement* e, const char* name) const;
  Vector3 Vec3(const TiXmlElement* e, const char* name) const;
  /// An OpenSim function element (Constant, LinearFunction, PolynomialFunction, SimmSpline,
  /// NaturalCubicSpline, MultiplierFunction, or a <function> wrapper of one).
  CoupledFunction Function(const TiXmlElement* e) const;
};

}  // namespace motid::internal
