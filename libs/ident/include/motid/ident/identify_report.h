// The report of an identification (what `motid identify` prints and writes): the JSON members of
// its summary, the text table on standard output, and the CSV tables of the base and standard
// parameters. Shared by the command and the bindings, so both give the same numbers.
#pragma once

#include <ostream>
#include <string>

#include "motid/core/json_writer.h"
#include "motid/ident/identify_from_logs.h"
#include "motid/model/model.h"

namespace motid {

/// The members of the identification summary, from "joints" to "warnings" (joints, method,
/// sample counts, condition number, fits, the consistent estimate and the base parameters), into
/// the open JSON object of `json`.
void WriteIdentifyReportMembers(const Model& model, const IdentifyFromLogsOptions& options,
                                const IdentifyFromLogsResult& result, JsonWriter* json);

/// The text summary: sizes, the fit per joint (and on validation data) and the base parameters.
void WriteIdentifyTable(const Model& model, const IdentifyFromLogsOptions& options,
                        const IdentifyFromLogsResult& result, std::ostream& out);

/// "index,expression,value,std_dev,relative_std_percent", one row per base parameter.
std::string BaseParametersCsv(const IdentifyFromLogsResult& result);

/// "name,value,prior", one row per standard parameter (value: the consistent estimate).
std::string StandardParametersCsv(const IdentifyFromLogsResult& result);

}  // namespace motid
