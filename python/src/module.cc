// The _motid extension module; the package motid (python/motid/__init__.py) re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_motid, m) {
  m.doc() =
      "motid: CMTM kinematics, dynamics and their O(N) Jacobians (Ayusawa & Yoshida, RSS 2017)";
  m.attr("__version__") = MOTID_VERSION;
  motid::python::BindErrors(m);
  motid::python::BindModel(m);
  motid::python::BindDynamics(m);
  motid::python::BindRegressor(m);
  motid::python::BindTrajectories(m);
#ifdef MOTID_PYTHON_PIPELINES
  motid::python::BindPipelines(m);
#ifdef MOTID_PYTHON_COMMANDS
  motid::python::BindCommands(m);
#endif
#endif
}
