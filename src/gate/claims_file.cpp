#include "lc3sim/gate/claims_file.h"

#include <cmath>
#include <filesystem>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/json/reader.h"

namespace lc3sim::gate {

std::string ClaimsJson(const std::vector<Claim>& claims) {
  json::Document document;
  document["comment"] =
      "lc3sim report claims: each claim's value is gated by `lc3sim check` against "
      "results/baseline.json";
  for (const Claim& c : claims) {
    document["claims"][c.id] = {{"source", c.source},     {"statement", c.statement},
                                {"evidence", c.evidence}, {"metric", c.metric},
                                {"value", c.value},       {"reproduced", c.reproduced},
                                {"abs", c.abs_tolerance}, {"rel", c.rel_tolerance}};
  }
  return json::ToText(document);
}

void WriteClaimsFile(const std::string& path, const std::vector<Claim>& claims) {
  WriteFileAtomically(path, ClaimsJson(claims));
}

bool IsReportFolder(const std::string& dir) {
  return std::filesystem::exists(std::filesystem::path(dir) / "claims.json");
}

std::vector<Claim> ReadClaimsFile(const std::string& path) {
  const json::Document document = json::ReadFile(path);
  const json::Value root(document, path);
  std::vector<Claim> claims;
  for (const auto& [id, entry] : root["claims"].Members()) {
    Claim c;
    c.id = id;
    c.source = entry["source"].String();
    c.statement = entry["statement"].String();
    c.evidence = entry["evidence"].String();
    c.metric = entry["metric"].String();
    c.value = entry["value"].NumberOrNull();
    c.reproduced = entry["reproduced"].Bool();
    c.abs_tolerance = entry["abs"].Number();
    c.rel_tolerance = entry["rel"].Number();
    claims.push_back(c);
  }
  return claims;
}

}  // namespace lc3sim::gate
