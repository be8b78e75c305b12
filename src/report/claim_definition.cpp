// The claims file's reader (docs/claims.md): every problem is an InputError naming the
// file, the line and the field.
#include "lc3sim/report/claim_definition.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "scenario/yaml_reader.h"

namespace lc3sim::report {
namespace {

using scenario::Index;
using scenario::Join;
using scenario::YamlReader;

// What an evaluator's items are: none, chains of runs (with or without a variant of their
// own), or scenarios' groups.
enum class Items { kNone, kChains, kChainsWithVariant, kGroups };

// What the placeholders of one template may name.
struct Names {
  std::set<std::string> numbers, texts;
  Items items = Items::kNone;  // the evaluator's items
  bool in_item = false;        // the item template
  bool allow_items = false;    // `{items}` (the evidence)
};

const char* const kRunSettings[] = {"sim.dt", "sim.duration", "sim.noise.q", "sim.noise.dq",
                                    "sim.delay_steps"};
const char* const kBenchFields[] = {"ratio_to_dls_lu", "median_us", "p99_us"};

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == separator)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

bool IsSetting(const std::string& field) {
  for (const char* name : kRunSettings) {
    if (field == name) return true;
  }
  const std::vector<std::string> parts = Split(field, '.');
  if (parts.size() != 4 || parts[0] != "chains" || parts[1].empty()) return false;
  const std::string leaf = parts[2] + "." + parts[3];
  return leaf == "task.damping" || leaf == "convergence.position" ||
         leaf == "convergence.orientation";
}

// "%.3f" from ".3f", "f", ".2g", ".1e"; empty when `spec` is none of these.
std::string PrintfSpec(const std::string& spec) {
  if (spec.empty()) return "";
  const char conversion = spec.back();
  if (conversion != 'f' && conversion != 'g' && conversion != 'e') return "";
  const std::string precision = spec.substr(0, spec.size() - 1);
  if (!precision.empty()) {
    if (precision[0] != '.' || precision.size() < 2 || precision.size() > 3) return "";
    for (size_t i = 1; i < precision.size(); ++i) {
      if (precision[i] < '0' || precision[i] > '9') return "";
    }
  }
  return "%" + spec;
}

class ClaimsParser {
 public:
  explicit ClaimsParser(const YamlReader& reader) : reader_(reader) {}

  std::vector<ClaimDefinition> Parse(const YAML::Node& root);

 private:
  using Fields = std::vector<std::string>;
  YAML::Node Require(const YAML::Node& map, const char* key, const std::string& field) const;
  std::vector<std::string> Strings(const YAML::Node& node, const std::string& field) const;
  std::vector<ChainRef> Chains(const YAML::Node& node, const std::string& field) const;
  const metrics::MetricDefinition* Metric(const YAML::Node& node, const std::string& field) const;
  const GroupField* Column(const YAML::Node& node, const std::string& field) const;
  Reduction ReductionOf(const YAML::Node& node, const std::string& field) const;
  std::vector<std::vector<const metrics::MetricDefinition*>> MetricsPerVariant(
      const YAML::Node& node, const std::string& field,
      const std::vector<std::string>& variants) const;
  VariantMetric Side(const YAML::Node& node, const std::string& field) const;

  EvaluatorCall ChainReduceCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall ChainRatioCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall ConfigurationCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall MeanDifferenceCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall GroupSumCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall GroupRatioCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall BenchRatioCall(const YAML::Node& p, const std::string& field) const;
  EvaluatorCall BenchMaxCall(const YAML::Node& p, const std::string& field) const;

  struct Evaluator {
    const char* name;
    Fields parameters;
    EvaluatorCall (ClaimsParser::*parse)(const YAML::Node&, const std::string&) const;
    Fields numbers, texts;
    Items items;
  };
  static const std::vector<Evaluator>& Evaluators();
  const Evaluator& Call(const YAML::Node& claim, const std::string& field,
                        EvaluatorCall& call) const;

  Placeholder ParsePlaceholder(const std::string& text, const Names& names, int line,
                               const std::string& field) const;
  Placeholder Reference(const std::string& ref, const Names& names, int line,
                        const std::string& field) const;
  Placeholder NameReference(const std::string& ref, const Names& names, int line,
                            const std::string& field) const;
  TextTemplate Template(const YAML::Node& node, const std::string& field, const Names& names) const;
  Condition ParseCondition(const YAML::Node& node, const std::string& field,
                           const Names& names) const;
  void Tolerance(const YAML::Node& node, const std::string& field, ClaimDefinition& c) const;
  Names ClaimNames(const YAML::Node& claim, const std::string& field, ClaimDefinition& c,
                   const Evaluator& evaluator) const;
  ClaimDefinition ParseClaim(const YAML::Node& claim, const std::string& field) const;

  const YamlReader& reader_;
  std::map<std::string, std::vector<std::string>> sets_;
};

YAML::Node ClaimsParser::Require(const YAML::Node& map, const char* key,
                                 const std::string& field) const {
  const YAML::Node node = map[key];
  if (!node) reader_.Fail(map, Join(field, key), "missing");
  return node;
}

// A sequence of names, or the name of one of the file's `sets`.
std::vector<std::string> ClaimsParser::Strings(const YAML::Node& node,
                                               const std::string& field) const {
  if (node.IsScalar()) {
    const auto found = sets_.find(node.Scalar());
    if (found == sets_.end())
      reader_.Fail(node, field,
                   "not a set of the file's 'sets', got " + YamlReader::Describe(node));
    return found->second;
  }
  reader_.RequireSequence(node, field);
  if (node.size() == 0) reader_.Fail(node, field, "expected at least one name");
  std::vector<std::string> names;
  for (size_t i = 0; i < node.size(); ++i)
    names.push_back(reader_.String(node[i], Index(field, i)));
  return names;
}

std::vector<ChainRef> ClaimsParser::Chains(const YAML::Node& node, const std::string& field) const {
  std::vector<ChainRef> chains;
  for (const std::string& name : Strings(node, field)) {
    const size_t slash = name.rfind('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == name.size())
      reader_.Fail(node, field, "expected RUN_PREFIX/CHAIN, got '" + name + "'");
    chains.push_back({name.substr(0, slash), name.substr(slash + 1)});
  }
  return chains;
}

const metrics::MetricDefinition* ClaimsParser::Metric(const YAML::Node& node,
                                                      const std::string& field) const {
  const std::string name = reader_.String(node, field);
  const metrics::MetricDefinition* metric = metrics::FindMetric(name);
  if (metric == nullptr || !metrics::IsScalar(*metric))
    reader_.Fail(node, field, "not a scalar metric of metrics.json, got '" + name + "'");
  return metric;
}

const GroupField* ClaimsParser::Column(const YAML::Node& node, const std::string& field) const {
  const std::string name = reader_.String(node, field);
  const GroupField* column = FindGroupField(name);
  if (column == nullptr)
    reader_.Fail(node, field, "not a numeric column of statistics.csv, got '" + name + "'");
  return column;
}

Reduction ClaimsParser::ReductionOf(const YAML::Node& node, const std::string& field) const {
  const std::string name = reader_.String(node, field);
  if (name == "max") return Reduction::kMax;
  if (name == "min") return Reduction::kMin;
  if (name == "sum") return Reduction::kSum;
  if (name == "mean") return Reduction::kMean;
  reader_.Fail(node, field, "expected max, min, sum or mean, got '" + name + "'");
}

// One metric for every variant, a list summed for every variant, or {variant: metric}.
std::vector<std::vector<const metrics::MetricDefinition*>> ClaimsParser::MetricsPerVariant(
    const YAML::Node& node, const std::string& field,
    const std::vector<std::string>& variants) const {
  std::vector<std::vector<const metrics::MetricDefinition*>> per_variant;
  if (node.IsMap()) {
    reader_.AllowKeys(node, field, variants);
    for (const std::string& variant : variants)
      per_variant.push_back({Metric(Require(node, variant.c_str(), field), Join(field, variant))});
    return per_variant;
  }
  std::vector<const metrics::MetricDefinition*> summed;
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) summed.push_back(Metric(node[i], Index(field, i)));
    if (summed.empty()) reader_.Fail(node, field, "expected at least one metric");
  } else {
    summed.push_back(Metric(node, field));
  }
  per_variant.assign(variants.size(), summed);
  return per_variant;
}

VariantMetric ClaimsParser::Side(const YAML::Node& node, const std::string& field) const {
  reader_.AllowKeys(node, field, {"variant", "metric"});
  return {reader_.String(Require(node, "variant", field), Join(field, "variant")),
          Metric(Require(node, "metric", field), Join(field, "metric"))};
}

EvaluatorCall ClaimsParser::ChainReduceCall(const YAML::Node& p, const std::string& field) const {
  ChainReduce call;
  call.chains = Chains(Require(p, "chains", field), Join(field, "chains"));
  call.variants = Strings(Require(p, "variants", field), Join(field, "variants"));
  call.metrics =
      MetricsPerVariant(Require(p, "metric", field), Join(field, "metric"), call.variants);
  call.reduce = ReductionOf(Require(p, "reduce", field), Join(field, "reduce"));
  return call;
}

EvaluatorCall ClaimsParser::ChainRatioCall(const YAML::Node& p, const std::string& field) const {
  ChainRatio call;
  call.chains = Chains(Require(p, "chains", field), Join(field, "chains"));
  call.numerator = Side(Require(p, "numerator", field), Join(field, "numerator"));
  call.denominator = Side(Require(p, "denominator", field), Join(field, "denominator"));
  call.reduce = ReductionOf(Require(p, "reduce", field), Join(field, "reduce"));
  return call;
}

EvaluatorCall ClaimsParser::ConfigurationCall(const YAML::Node& p, const std::string& field) const {
  ConfigurationDifference call;
  call.chains = Chains(Require(p, "chains", field), Join(field, "chains"));
  call.variant = reader_.String(Require(p, "variant", field), Join(field, "variant"));
  call.other = reader_.String(Require(p, "other", field), Join(field, "other"));
  return call;
}

EvaluatorCall ClaimsParser::MeanDifferenceCall(const YAML::Node& p,
                                               const std::string& field) const {
  MeanDifference call;
  call.chains = Chains(Require(p, "chains", field), Join(field, "chains"));
  call.metric = Metric(Require(p, "metric", field), Join(field, "metric"));
  call.variant = reader_.String(Require(p, "variant", field), Join(field, "variant"));
  call.baseline = reader_.String(Require(p, "baseline", field), Join(field, "baseline"));
  return call;
}

EvaluatorCall ClaimsParser::GroupSumCall(const YAML::Node& p, const std::string& field) const {
  GroupSum call;
  call.scenarios = Strings(Require(p, "scenarios", field), Join(field, "scenarios"));
  call.variant = reader_.String(Require(p, "variant", field), Join(field, "variant"));
  call.field = Column(Require(p, "column", field), Join(field, "column"));
  return call;
}

EvaluatorCall ClaimsParser::GroupRatioCall(const YAML::Node& p, const std::string& field) const {
  GroupRatio call;
  call.scenarios = Strings(Require(p, "scenarios", field), Join(field, "scenarios"));
  call.numerator = reader_.String(Require(p, "numerator", field), Join(field, "numerator"));
  call.denominator = reader_.String(Require(p, "denominator", field), Join(field, "denominator"));
  call.field = Column(Require(p, "column", field), Join(field, "column"));
  call.reduce = ReductionOf(Require(p, "reduce", field), Join(field, "reduce"));
  return call;
}

EvaluatorCall ClaimsParser::BenchRatioCall(const YAML::Node& p, const std::string& field) const {
  return BenchRatio{reader_.String(Require(p, "robot", field), Join(field, "robot")),
                    reader_.String(Require(p, "method", field), Join(field, "method"))};
}

EvaluatorCall ClaimsParser::BenchMaxCall(const YAML::Node& p, const std::string& field) const {
  return BenchMaxP99{Strings(Require(p, "methods", field), Join(field, "methods"))};
}

const std::vector<ClaimsParser::Evaluator>& ClaimsParser::Evaluators() {
  using P = ClaimsParser;
  static const std::vector<Evaluator> evaluators = {
      {"chain_reduce",
       {"chains", "variants", "metric", "reduce"},
       &P::ChainReduceCall,
       {"failed_runs"},
       {},
       Items::kChainsWithVariant},
      {"chain_ratio",
       {"chains", "numerator", "denominator", "reduce"},
       &P::ChainRatioCall,
       {},
       {},
       Items::kChains},
      {"final_configuration_difference",
       {"chains", "variant", "other"},
       &P::ConfigurationCall,
       {},
       {},
       Items::kChains},
      {"mean_difference",
       {"chains", "metric", "variant", "baseline"},
       &P::MeanDifferenceCall,
       {"mean", "baseline_mean", "reduction"},
       {},
       Items::kNone},
      {"group_sum", {"scenarios", "variant", "column"}, &P::GroupSumCall, {}, {}, Items::kNone},
      {"group_ratio",
       {"scenarios", "numerator", "denominator", "column", "reduce"},
       &P::GroupRatioCall,
       {},
       {},
       Items::kGroups},
      {"bench_ratio", {"robot", "method"}, &P::BenchRatioCall, {}, {}, Items::kNone},
      {"bench_max_p99", {"methods"}, &P::BenchMaxCall, {}, {"slowest"}, Items::kNone},
  };
  return evaluators;
}

// `evaluator` and `parameters` of a claim or of one of its `also` numbers.
const ClaimsParser::Evaluator& ClaimsParser::Call(const YAML::Node& claim, const std::string& field,
                                                  EvaluatorCall& call) const {
  const YAML::Node name_node = Require(claim, "evaluator", field);
  const std::string name = reader_.String(name_node, Join(field, "evaluator"));
  for (const Evaluator& evaluator : Evaluators()) {
    if (name != evaluator.name) continue;
    const YAML::Node parameters = Require(claim, "parameters", field);
    reader_.AllowKeys(parameters, Join(field, "parameters"), evaluator.parameters);
    call = (this->*evaluator.parse)(parameters, Join(field, "parameters"));
    return evaluator;
  }
  std::string known;
  for (const Evaluator& evaluator : Evaluators())
    known += std::string(known.empty() ? "" : ", ") + evaluator.name;
  reader_.Fail(name_node, Join(field, "evaluator"),
               "unknown evaluator '" + name + "' (known: " + known + ")");
}

// A name in a template: a number or text of the claim, or in an item template the item's
// own fields and metrics (`METRIC`, `VARIANT.METRIC`; group items `VARIANT.COLUMN`).
Placeholder ClaimsParser::NameReference(const std::string& ref, const Names& names, int line,
                                        const std::string& field) const {
  Placeholder p;
  p.parts = {ref};
  if (names.in_item) {
    if (ref == "value" || ref == "scenario") return p;
    if (ref == "chain" && names.items != Items::kGroups) return p;
    if (ref == "variant" && names.items == Items::kChainsWithVariant) return p;
    p.kind = Placeholder::Kind::kItemStat;
    const bool groups = names.items == Items::kGroups;
    const metrics::MetricDefinition* own = metrics::FindMetric(ref);
    if (!groups && names.items == Items::kChainsWithVariant && own && metrics::IsScalar(*own)) {
      p.parts = {""};
      p.metric = own;
      return p;
    }
    const size_t dot = ref.find('.');
    if (dot != std::string::npos && dot > 0) {
      const std::string name = ref.substr(dot + 1);
      p.parts = {ref.substr(0, dot)};
      if (groups) p.field = FindGroupField(name);
      if (!groups) p.metric = metrics::FindMetric(name);
      if (p.field || (p.metric && metrics::IsScalar(*p.metric))) return p;
    }
    reader_.Fail(line, field,
                 "'{" + ref + "}' is not a field of this evaluator's items (value, scenario" +
                     std::string(groups ? ", VARIANT.COLUMN" : ", chain, VARIANT.METRIC") + ")");
  }
  if (ref == "items" && names.allow_items) {
    p.kind = Placeholder::Kind::kItems;
    return p;
  }
  if (names.numbers.count(ref) || names.texts.count(ref)) return p;
  std::string known;
  for (const auto& set : {names.numbers, names.texts}) {
    for (const std::string& name : set) known += (known.empty() ? "" : ", ") + name;
  }
  reader_.Fail(line, field, "unknown name '{" + ref + "}' (this claim has: " + known + ")");
}

// `run RUN/CHAIN/METRIC`, `setting RUN/FIELD`, `group SCENARIO/VARIANT/COLUMN`,
// `bench ROBOT/METHOD/FIELD`, or a name.
Placeholder ClaimsParser::Reference(const std::string& ref, const Names& names, int line,
                                    const std::string& field) const {
  const size_t space = ref.find(' ');
  if (space == std::string::npos) return NameReference(ref, names, line, field);
  const std::string kind = ref.substr(0, space);
  Placeholder p;
  p.parts = Split(ref.substr(space + 1), '/');
  for (const std::string& part : p.parts) {
    if (part.empty()) reader_.Fail(line, field, "'{" + ref + "}' has an empty part");
  }
  const size_t parts = p.parts.size();
  if (kind == "run" && parts == 3) {
    p.kind = Placeholder::Kind::kRun;
    p.metric = metrics::FindMetric(p.parts[2]);
    if (p.metric && metrics::IsScalar(*p.metric)) return p;
    reader_.Fail(line, field, "'{" + ref + "}': not a scalar metric of metrics.json");
  }
  if (kind == "setting" && parts == 2) {
    p.kind = Placeholder::Kind::kSetting;
    if (IsSetting(p.parts[1])) return p;
    reader_.Fail(line, field,
                 "'{" + ref +
                     "}': settings are sim.dt, sim.duration, sim.noise.q, sim.noise.dq, "
                     "sim.delay_steps and chains.CHAIN.{task.damping, convergence.position, "
                     "convergence.orientation}");
  }
  if (kind == "group" && parts == 3) {
    p.kind = Placeholder::Kind::kGroup;
    p.field = FindGroupField(p.parts[2]);
    if (p.field) return p;
    reader_.Fail(line, field, "'{" + ref + "}': not a numeric column of statistics.csv");
  }
  if (kind == "bench" && parts == 3) {
    p.kind = Placeholder::Kind::kBench;
    for (const char* name : kBenchFields) {
      if (p.parts[2] == name) return p;
    }
    reader_.Fail(line, field, "'{" + ref + "}': timings are ratio_to_dls_lu, median_us, p99_us");
  }
  reader_.Fail(line, field,
               "'{" + ref +
                   "}' is not run RUN/CHAIN/METRIC, setting RUN/FIELD, group "
                   "SCENARIO/VARIANT/COLUMN or bench ROBOT/METHOD/FIELD");
}

// The text between braces: REF[|SCALE][:SPEC].
Placeholder ClaimsParser::ParsePlaceholder(const std::string& text, const Names& names, int line,
                                           const std::string& field) const {
  std::string ref = text, scale, spec;
  const size_t colon = ref.find(':');
  if (colon != std::string::npos) {
    spec = ref.substr(colon + 1);
    ref.resize(colon);
  }
  const size_t bar = ref.find('|');
  if (bar != std::string::npos) {
    scale = ref.substr(bar + 1);
    ref.resize(bar);
  }
  Placeholder p = Reference(ref, names, line, field);
  if (!spec.empty()) {
    p.spec = PrintfSpec(spec);
    if (p.spec.empty())
      reader_.Fail(line, field, "'{" + text + "}': format '" + spec + "' is not .Nf, .Ng or .Ne");
  }
  if (scale == "mm" || scale == "mrad") {
    p.scale = 1e3;
  } else if (scale == "percent") {
    p.scale = 100.0;
  } else if (bar != std::string::npos) {
    reader_.Fail(line, field, "'{" + text + "}': scale '" + scale + "' is not mm, mrad or percent");
  }
  return p;
}

TextTemplate ClaimsParser::Template(const YAML::Node& node, const std::string& field,
                                    const Names& names) const {
  const std::string text = reader_.String(node, field);
  TextTemplate parsed;
  parsed.field = field;
  parsed.line = YamlReader::Line(node);
  std::string literal;
  for (size_t at = 0; at < text.size(); ++at) {
    if (text[at] == '}') reader_.Fail(node, field, "a '}' without its '{'");
    if (text[at] != '{') {
      literal += text[at];
      continue;
    }
    const size_t close = text.find('}', at);
    if (close == std::string::npos) reader_.Fail(node, field, "a '{' without its '}'");
    if (text.find('{', at + 1) < close) reader_.Fail(node, field, "a '{' inside a placeholder");
    if (!literal.empty()) parsed.pieces.emplace_back(literal);
    literal.clear();
    parsed.pieces.emplace_back(
        ParsePlaceholder(text.substr(at + 1, close - at - 1), names, parsed.line, field));
    at = close;
  }
  if (!literal.empty()) parsed.pieces.emplace_back(literal);
  return parsed;
}

// "value <= limit", "failed_runs == 0", "damped_least > factor * value".
Condition ClaimsParser::ParseCondition(const YAML::Node& node, const std::string& field,
                                       const Names& names) const {
  Condition c;
  c.text = reader_.String(node, field);
  std::vector<std::string> tokens;
  for (const std::string& token : Split(c.text, ' ')) {
    if (!token.empty()) tokens.push_back(token);
  }
  const auto fail = [&](const std::string& problem) {
    reader_.Fail(node, field, problem + ", got '" + c.text + "'");
  };
  if (tokens.size() != 3 && !(tokens.size() == 5 && tokens[3] == "*"))
    fail("expected 'NAME OP NUMBER', 'NAME OP NAME' or 'NAME OP FACTOR * NAME'");
  const auto number = [&](const std::string& token) { return names.numbers.count(token) > 0; };
  if (!number(tokens[0])) fail("'" + tokens[0] + "' is not a number of this claim");
  c.lhs = tokens[0];
  const std::map<std::string, Condition::Op> ops = {{"<", Condition::Op::kLess},
                                                    {"<=", Condition::Op::kLessEqual},
                                                    {">", Condition::Op::kGreater},
                                                    {">=", Condition::Op::kGreaterEqual},
                                                    {"==", Condition::Op::kEqual}};
  if (!ops.count(tokens[1])) fail("the comparison is one of <, <=, >, >=, ==");
  c.op = ops.at(tokens[1]);
  char* end = nullptr;
  const double literal = std::strtod(tokens[2].c_str(), &end);
  if (*end == '\0') {
    if (!std::isfinite(literal)) fail("'" + tokens[2] + "' is not a finite number");
    c.factor_value = literal;
  } else if (number(tokens[2])) {
    (tokens.size() == 5 ? c.factor : c.name) = tokens[2];
  } else {
    fail("'" + tokens[2] + "' is neither a number nor a name of this claim");
  }
  if (tokens.size() == 5) {
    if (!number(tokens[4])) fail("'" + tokens[4] + "' is not a number of this claim");
    c.name = tokens[4];
  }
  return c;
}

void ClaimsParser::Tolerance(const YAML::Node& node, const std::string& field,
                             ClaimDefinition& c) const {
  reader_.AllowKeys(node, field, {"abs", "rel"});
  c.abs_tolerance = reader_.Number(Require(node, "abs", field), Join(field, "abs"));
  c.rel_tolerance = reader_.Number(Require(node, "rel", field), Join(field, "rel"));
  if (c.abs_tolerance < 0.0) reader_.Fail(node["abs"], Join(field, "abs"), "must be ≥ 0");
  if (c.rel_tolerance < 0.0) reader_.Fail(node["rel"], Join(field, "rel"), "must be ≥ 0");
}

// The claim's numbers: value, the evaluator's, `also` and `thresholds`, each named once.
Names ClaimsParser::ClaimNames(const YAML::Node& claim, const std::string& field,
                               ClaimDefinition& c, const Evaluator& evaluator) const {
  Names names;
  names.numbers = {"value"};
  names.numbers.insert(evaluator.numbers.begin(), evaluator.numbers.end());
  names.texts.insert(evaluator.texts.begin(), evaluator.texts.end());
  names.items = evaluator.items;
  const auto add = [&](const YAML::Node& key, const std::string& at) {
    const std::string name = reader_.String(key, at);
    if (names.numbers.count(name) || names.texts.count(name) || name == "items")
      reader_.Fail(key, at, "the name '" + name + "' is taken");
    names.numbers.insert(name);
    return name;
  };
  if (const YAML::Node also = claim["also"]) {
    reader_.RequireMap(also, Join(field, "also"));
    for (const auto& entry : also) {
      const std::string at = Join(Join(field, "also"), entry.first.Scalar());
      reader_.AllowKeys(entry.second, at, {"evaluator", "parameters"});
      EvaluatorCall call;
      Call(entry.second, at, call);
      c.also.emplace_back(add(entry.first, at), call);
    }
  }
  if (const YAML::Node thresholds = claim["thresholds"]) {
    reader_.RequireMap(thresholds, Join(field, "thresholds"));
    for (const auto& entry : thresholds) {
      const std::string at = Join(Join(field, "thresholds"), entry.first.Scalar());
      const std::string name = add(entry.first, at);
      c.thresholds.emplace_back(name, reader_.Number(entry.second, at));
    }
  }
  return names;
}

ClaimDefinition ClaimsParser::ParseClaim(const YAML::Node& node, const std::string& field) const {
  reader_.AllowKeys(
      node, field,
      {"id", "source", "statement", "metric", "evaluator", "parameters", "also", "thresholds",
       "reproduced_when", "tolerance", "evidence", "item", "separator"});
  ClaimDefinition c;
  c.file = reader_.file();
  c.line = YamlReader::Line(node);
  c.id = reader_.String(Require(node, "id", field), Join(field, "id"));
  c.source = reader_.String(Require(node, "source", field), Join(field, "source"));
  const Evaluator& evaluator = Call(node, field, c.evaluator);
  Names names = ClaimNames(node, field, c, evaluator);
  c.statement = Template(Require(node, "statement", field), Join(field, "statement"), names);
  c.metric = Template(Require(node, "metric", field), Join(field, "metric"), names);
  const YAML::Node conditions = Require(node, "reproduced_when", field);
  reader_.RequireSequence(conditions, Join(field, "reproduced_when"));
  for (size_t i = 0; i < conditions.size(); ++i) {
    c.reproduced_when.push_back(
        ParseCondition(conditions[i], Index(Join(field, "reproduced_when"), i), names));
  }
  Tolerance(Require(node, "tolerance", field), Join(field, "tolerance"), c);
  names.allow_items = evaluator.items != Items::kNone;
  c.evidence = Template(Require(node, "evidence", field), Join(field, "evidence"), names);
  bool uses_items = false;
  for (const auto& piece : c.evidence.pieces) {
    const auto* p = std::get_if<Placeholder>(&piece);
    uses_items = uses_items || (p && p->kind == Placeholder::Kind::kItems);
  }
  if (uses_items != static_cast<bool>(node["item"])) {
    reader_.Fail(uses_items ? node : node["item"], Join(field, "item"),
                 uses_items ? "missing: the evidence writes {items}"
                            : "given, but the evidence writes no {items}");
  }
  if (uses_items) {
    Names item_names = names;
    item_names.in_item = true;
    c.item = Template(node["item"], Join(field, "item"), item_names);
  }
  if (node["separator"]) c.separator = reader_.String(node["separator"], Join(field, "separator"));
  return c;
}

std::vector<ClaimDefinition> ClaimsParser::Parse(const YAML::Node& root) {
  reader_.AllowKeys(root, "", {"sets", "claims"});
  if (const YAML::Node sets = root["sets"]) {
    reader_.RequireMap(sets, "sets");
    for (const auto& entry : sets) {
      const std::string name = entry.first.Scalar();
      sets_[name] = Strings(entry.second, Join("sets", name));
    }
  }
  const YAML::Node claims = Require(root, "claims", "");
  reader_.RequireSequence(claims, "claims");
  std::vector<ClaimDefinition> definitions;
  std::set<std::string> ids;
  for (size_t i = 0; i < claims.size(); ++i) {
    definitions.push_back(ParseClaim(claims[i], Index("claims", i)));
    if (!ids.insert(definitions.back().id).second) {
      reader_.Fail(claims[i]["id"], Join(Index("claims", i), "id"),
                   "the id '" + definitions.back().id + "' is taken by an earlier claim");
    }
  }
  return definitions;
}

}  // namespace

std::vector<ClaimDefinition> ParseClaimDefinitions(const std::string& text,
                                                   const std::string& file) {
  const YamlReader reader(file);
  return ClaimsParser(reader).Parse(reader.Parse(text));
}

std::vector<ClaimDefinition> LoadClaimDefinitions(const std::string& path) {
  const YamlReader reader(path);
  return ClaimsParser(reader).Parse(reader.Load());
}

}  // namespace lc3sim::report
