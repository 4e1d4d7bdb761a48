// The CSV tables of an identification that `motid identify` writes: the base and the standard
// parameters (the JSON summary is identify_summary.h).
#pragma once

#include <string>

#include "motid/ident/identify_from_logs.h"

namespace motid {

/// "index,expression,value,std_dev,relative_std_percent", one row per base parameter.
std::string BaseParametersCsv(const IdentifyFromLogsResult& result);

/// "name,value,prior", one row per standard parameter (value: the consistent estimate).
std::string StandardParametersCsv(const IdentifyFromLogsResult& result);

}  // namespace motid
