// Evaluating the claims of the claims file (docs/claims.md): the evaluators' numbers, the
// verdict, and the text templates filled in.
#include "lc3sim/report/claims.h"

#include <stdexcept>

#include "lc3sim/common/input_error.h"
#include "report/format.h"
#include "report/lookup.h"

namespace lc3sim::report {
namespace {

// What a template's placeholders can name: the claim's numbers and texts, and, in an item
// template, the item.
struct Scope {
  const Evidence& evidence;
  const std::map<std::string, double>& numbers;
  const std::map<std::string, std::string>& texts;
  const EvaluatedItem* item = nullptr;
  std::string items;  // the rendered item list
};

// A resolved placeholder: a number or a text.
struct Filled {
  bool is_text = false;
  double number = 0.0;
  std::string text;
};

template <typename Map>
const typename Map::mapped_type& At(const Map& map, const std::string& key,
                                    const std::string& what) {
  const auto found = map.find(key);
  if (found == map.end()) throw std::out_of_range("report: " + what + " '" + key + "' is missing");
  return found->second;
}

Filled Text(std::string text) { return {true, 0.0, std::move(text)}; }
Filled Number(double number) { return {false, number, ""}; }

Filled FillName(const Placeholder& p, const Scope& scope) {
  const std::string& name = p.parts[0];
  if (scope.item != nullptr) {
    if (name == "value") return Number(scope.item->value);
    if (name == "scenario") return Text(scope.item->prefix);
    if (name == "chain") return Text(scope.item->chain);
    if (name == "variant") return Text(scope.item->variant);
  }
  if (scope.numbers.count(name)) return Number(scope.numbers.at(name));
  return Text(At(scope.texts, name, "claim text"));
}

// `METRIC` or `VARIANT.METRIC` of an item: a chain metric, or a group's column.
double FillItemStat(const Placeholder& p, const Scope& scope) {
  const EvaluatedItem& item = *scope.item;
  const std::string& variant = p.parts[0].empty() ? item.variant : p.parts[0];
  if (p.field != nullptr)
    return p.field->value(FindGroup(scope.evidence.groups, item.prefix, variant));
  return metrics::ValueOf(*p.metric,
                          FindChain(scope.evidence.runs, RunId(item.prefix, variant), item.chain))
      .AsNumber();
}

double FillBench(const Placeholder& p, const Evidence& evidence) {
  const bench::MethodTiming& m = bench::Find(evidence.bench, p.parts[0], p.parts[1]);
  if (p.parts[2] == "ratio_to_dls_lu") return m.ratio_to_dls_lu;
  return p.parts[2] == "median_us" ? m.timing.median_us : m.timing.p99_us;
}

Filled Fill(const Placeholder& p, const Scope& scope) {
  using Kind = Placeholder::Kind;
  const Evidence& evidence = scope.evidence;
  switch (p.kind) {
    case Kind::kName:
      return FillName(p, scope);
    case Kind::kItemStat:
      return Number(FillItemStat(p, scope));
    case Kind::kItems:
      return Text(scope.items);
    case Kind::kRun:
      return Number(
          metrics::ValueOf(*p.metric, FindChain(evidence.runs, p.parts[0], p.parts[1])).AsNumber());
    case Kind::kSetting:
      return Number(At(At(evidence.settings, p.parts[0], "settings of run"), p.parts[1],
                       "setting of run " + p.parts[0] + ":"));
    case Kind::kGroup:
      return Number(p.field->value(FindGroup(evidence.groups, p.parts[0], p.parts[1])));
    case Kind::kBench:
      return Number(FillBench(p, evidence));
  }
  return Text("");
}

std::string Render(const TextTemplate& text, const Scope& scope, const ClaimDefinition& claim) {
  std::string out;
  for (const auto& piece : text.pieces) {
    if (const auto* literal = std::get_if<std::string>(&piece)) {
      out += *literal;
      continue;
    }
    const Placeholder& p = std::get<Placeholder>(piece);
    const Filled filled = Fill(p, scope);
    if (filled.is_text) {
      if (p.scale != 1.0 || !p.spec.empty())
        throw InputError(claim.file, text.line, text.field,
                         "'" + p.parts[0] + "' is a text: it takes no scale or format");
      out += filled.text;
      continue;
    }
    const double v = p.scale * filled.number;
    // Without a format, a whole number is written whole (step counts), others as %g.
    const bool whole = std::abs(v) < 1e15 && v == std::floor(v);
    out += p.spec.empty() ? Format(whole ? "%.0f" : "%g", v) : Format(p.spec.c_str(), v);
  }
  return out;
}

bool Holds(const Condition& c, const std::map<std::string, double>& numbers) {
  const double lhs = numbers.at(c.lhs);
  const double factor = c.factor.empty() ? c.factor_value : numbers.at(c.factor);
  const double rhs = c.name.empty() ? factor : factor * numbers.at(c.name);
  switch (c.op) {
    case Condition::Op::kLess:
      return lhs < rhs;
    case Condition::Op::kLessEqual:
      return lhs <= rhs;
    case Condition::Op::kGreater:
      return lhs > rhs;
    case Condition::Op::kGreaterEqual:
      return lhs >= rhs;
    case Condition::Op::kEqual:
      return lhs == rhs;
  }
  return false;
}

}  // namespace

const char* EvaluatorName(const EvaluatorCall& call) {
  static const char* const kNames[] = {
      "chain_reduce",    "chain_ratio",  "final_configuration_difference",
      "mean_difference", "group_sum",    "group_ratio",
      "bench_ratio",     "bench_max_p99"};
  static_assert(std::size(kNames) == std::variant_size_v<EvaluatorCall>);
  return kNames[call.index()];
}

Claim EvaluateClaim(const ClaimDefinition& definition, const Evidence& evidence) {
  const Evaluation main = Evaluate(definition.evaluator, evidence);
  std::map<std::string, double> numbers = main.numbers;
  numbers["value"] = main.value;
  for (const auto& [name, call] : definition.also) numbers[name] = Evaluate(call, evidence).value;
  for (const auto& [name, threshold] : definition.thresholds) numbers[name] = threshold;

  Scope scope{evidence, numbers, main.texts, nullptr, ""};
  for (size_t i = 0; i < main.items.size(); ++i) {
    const Scope in_item{evidence, numbers, main.texts, &main.items[i], ""};
    scope.items +=
        (i == 0 ? "" : definition.separator) + Render(definition.item, in_item, definition);
  }
  Claim claim;
  claim.id = definition.id;
  claim.source = definition.source;
  claim.statement = Render(definition.statement, scope, definition);
  claim.metric = Render(definition.metric, scope, definition);
  claim.evidence = Render(definition.evidence, scope, definition);
  claim.value = main.value;
  claim.reproduced = true;
  for (const Condition& condition : definition.reproduced_when)
    claim.reproduced = claim.reproduced && Holds(condition, numbers);
  claim.abs_tolerance = definition.abs_tolerance;
  claim.rel_tolerance = definition.rel_tolerance;
  return claim;
}

std::vector<Claim> EvaluateClaims(const std::vector<ClaimDefinition>& definitions,
                                  const Evidence& evidence) {
  std::vector<Claim> claims;
  for (const ClaimDefinition& definition : definitions)
    claims.push_back(EvaluateClaim(definition, evidence));
  return claims;
}

}  // namespace lc3sim::report
