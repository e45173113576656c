#pragma once
// Minimal JSON text for rubcms's report.json: values are built as strings
// (numbers in shortest round-trip form, NaN/Inf as null), objects keep the
// order their members are given in.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace rub::cms::json {

using Members = std::vector<std::pair<std::string, std::string>>;

std::string string(const std::string& s);
std::string number(double x);
std::string integer(long long x);
std::string boolean(bool b);
inline std::string null() { return "null"; }
std::string array(const std::vector<std::string>& values);  // values already JSON text
std::string numbers(const Eigen::VectorXd& values);
std::string strings(const std::vector<std::string>& values);
// An object with its members indented by `indent` spaces per level (level of this object).
std::string object(const Members& members, int level = 0);
// An object on one line: {"a": 1, "b": 2}.
std::string inline_object(const Members& members);

}  // namespace rub::cms::json
