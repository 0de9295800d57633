// Reading and validation of case files (data/cases/*.yaml) and lubricant files
// (data/lubricants/*.yaml). Every field is checked for presence, type, sign and a physically
// sensible range; all problems are collected and thrown together as one InputError
// (one message per problem: file:line:column, key, value, unit, allowed range).
#pragma once

#include <string>

#include "src/model/bearing_case.h"

namespace rebdyn {

// Reads and validates a case file. `lubricant:` is a name (FindLubricantFile, from the case's
// folder), a path ending in .yaml (relative to the case's folder) or an inline map. Throws
// InputError.
BearingCase ReadCaseFile(const std::string& path);

// The same for a case given as YAML text (an edited case: a sweep point, Python's dict).
// `path` names it in messages and its folder is where the lubricant is looked for (as for a
// file there); it need not exist. Throws InputError.
BearingCase ReadCaseText(const std::string& text, const std::string& path);

// The lubricant file NAME.yaml, looked for in order in: `folder` (a case's or a traction data
// file's), `folder`/../lubricants, $REBDYN_LUBRICANT_DIR, each `lubricants` folder of the
// colon-separated $REBDYN_DATA_PATH, the installed share/rebdyn/lubricants, and the source tree's
// data/lubricants. A name ending in .yaml/.yml is a path, taken relative to `folder`. Throws
// InputError listing the places tried.
std::string FindLubricantFile(const std::string& name, const std::string& folder);
// true if `name` is a path to a lubricant file (ends in .yaml or .yml), not a name to find.
bool IsLubricantFilePath(const std::string& name);

// Reads and validates a lubricant file. Throws InputError.
Lubricant ReadLubricantFile(const std::string& path);
// The same for a lubricant given as YAML text; `path` names it in messages. Throws InputError.
Lubricant ReadLubricantText(const std::string& text, const std::string& path);

}  // namespace rebdyn
