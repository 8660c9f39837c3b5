// Parser of the genome description language; the grammar is in docs/genome-language.md.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/genome/description.h"
#include "engine/genome/description_lexer.h"
#include "engine/genome/description_schema.h"
#include "engine/genome/limits.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string_view source)
      : tokens_(std::move(tokens)), source_(source) {}

  Result<Description> Parse() {
    Description description = EmptyDescription();
    description.source = std::string(source_);
    SkipBlankLines();
    if (Status s = ParseHeader(description); !s.ok()) return s;
    std::vector<std::string> declared_parts;
    while (!AtEnd()) {
      SkipBlankLines();
      if (AtEnd()) break;
      const Token& keyword = Peek();
      Status s;
      if (IsWord(keyword, "rate")) {
        Next();
        s = ParseRate(&description.rate);
      } else if (IsWord(keyword, "limit")) {
        s = ParseTopLimit(description);
      } else if (IsWord(keyword, "part")) {
        s = ParsePart(description, declared_parts);
      } else if (IsWord(keyword, "neuron")) {
        s = ParseNeuronType(description);
      } else if (IsWord(keyword, "controller")) {
        s = ParseController(description);
      } else if (IsWord(keyword, "description")) {
        s = ErrorAt(keyword, "a file holds one description; 'description' appears again");
      } else {
        s = ErrorAt(keyword, "expected 'rate', 'limit', 'part', 'neuron' or 'controller', found " +
                                 Quote(keyword));
      }
      if (!s.ok()) return s;
      if (Status end = ExpectEndOfLine(); !end.ok()) return end;
    }
    if (Status s = CheckComplete(description, declared_parts); !s.ok()) return s;
    return description;
  }

 private:
  // ---- token access ----
  bool AtEnd() const { return pos_ + 1 >= tokens_.size(); }
  const Token& Peek() const { return tokens_[pos_]; }
  const Token& Next() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  static bool IsWord(const Token& t, std::string_view word) {
    return t.kind == TokenKind::kWord && t.text == word;
  }
  static std::string Quote(const Token& t) {
    if (t.kind == TokenKind::kEndOfLine) return "the end of the line";
    if (t.kind == TokenKind::kString) return "\"" + t.text + "\"";
    return "'" + t.text + "'";
  }
  Status ErrorAt(const Token& t, const std::string& message) const {
    return Status::InvalidInput(std::string(source_) + ":" + std::to_string(t.line) + ":" +
                                std::to_string(t.column) + ": " + message);
  }
  Status ErrorAtLine(int line, const std::string& message) const {
    return Status::InvalidInput(std::string(source_) + ":" + std::to_string(line) + ": " + message);
  }
  void SkipBlankLines() {
    while (!AtEnd() && Peek().kind == TokenKind::kEndOfLine) Next();
  }
  Status ExpectEndOfLine() {
    const Token& t = Peek();
    if (t.kind != TokenKind::kEndOfLine) {
      return ErrorAt(t, "expected the end of the line, found " + Quote(t));
    }
    Next();
    return Status::Ok();
  }
  Status Expect(TokenKind kind, const std::string& what) {
    const Token& t = Peek();
    if (t.kind != kind) return ErrorAt(t, "expected " + what + ", found " + Quote(t));
    Next();
    return Status::Ok();
  }
  Result<std::string> ExpectWord(const std::string& what) {
    const Token& t = Peek();
    if (t.kind != TokenKind::kWord) return ErrorAt(t, "expected " + what + ", found " + Quote(t));
    return Next().text;
  }
  Result<double> ExpectNumber(const std::string& what) {
    const Token& t = Peek();
    if (t.kind != TokenKind::kNumber) {
      return ErrorAt(t, "expected " + what + " (a number), found " + Quote(t));
    }
    std::optional<double> value = ParseFiniteDouble(t.text);
    if (!value) return ErrorAt(t, "'" + t.text + "' is not a finite double (" + what + ")");
    Next();
    return *value;
  }
  Result<int64_t> ExpectInteger(const std::string& what) {
    const Token& t = Peek();
    if (t.kind != TokenKind::kNumber) {
      return ErrorAt(t, "expected " + what + " (an integer), found " + Quote(t));
    }
    std::optional<int64_t> value = ParseInt64(t.text);
    if (!value) {
      return ErrorAt(t, "'" + t.text + "' is not an integer within 64 bits (" + what + ")");
    }
    Next();
    return *value;
  }
  Result<double> ExpectProbability(const std::string& what) {
    const Token& at = Peek();
    Result<double> value = ExpectNumber(what);
    if (!value.ok()) return value;
    if (*value < 0 || *value > 1) {
      return ErrorAt(at, what + " " + at.text + " is outside [0, 1]");
    }
    return value;
  }

  // ---- statements ----
  Status ParseHeader(Description& description) {
    const Token& keyword = Peek();
    if (!IsWord(keyword, "description")) {
      if (keyword.kind == TokenKind::kEndOfLine) {
        return ErrorAt(keyword, "empty description: expected 'description \"NAME\" version " +
                                    std::to_string(kDescriptionLanguageVersion) + "'");
      }
      return ErrorAt(keyword,
                     "expected 'description \"NAME\" version N' first, found " + Quote(keyword));
    }
    Next();
    const Token& name = Peek();
    if (name.kind != TokenKind::kString) {
      return ErrorAt(name, "expected the description's name in quotes, found " + Quote(name));
    }
    description.name = Next().text;
    if (!IsWord(Peek(), "version")) {
      return ErrorAt(Peek(), "expected 'version', found " + Quote(Peek()));
    }
    Next();
    const Token& version_token = Peek();
    Result<int64_t> version = ExpectInteger("the language version");
    if (!version.ok()) return version.status();
    if (*version > kDescriptionLanguageVersion) {
      return ErrorAt(version_token, "language version " + version_token.text +
                                        " is newer than this forage reads (" +
                                        std::to_string(kDescriptionLanguageVersion) + ")");
    }
    if (*version < 1) return ErrorAt(version_token, "language versions start at 1");
    return ExpectEndOfLine();
  }

  Status ParseRate(double* rate) {
    Result<double> value = ExpectProbability("mutation rate");
    if (!value.ok()) return value.status();
    *rate = *value;
    return Status::Ok();
  }

  Status ParseTopLimit(Description& description) {
    Next();
    const Token& what = Peek();
    Result<std::string> name = ExpectWord("a limit name ('blocks')");
    if (!name.ok()) return name.status();
    if (*name != "blocks") {
      return ErrorAt(what, "unknown limit '" + *name +
                               "' (expected 'blocks'; part limits go "
                               "inside their part)");
    }
    const Token& at = Peek();
    Result<int64_t> cap = ExpectInteger("the block cap");
    if (!cap.ok()) return cap.status();
    if (*cap < 2 || *cap > static_cast<int64_t>(limits::kMaxBlockCap)) {
      return ErrorAt(at, "block cap " + at.text + " is outside [2, " +
                             std::to_string(limits::kMaxBlockCap) + "]");
    }
    description.block_cap = static_cast<uint32_t>(*cap);
    return Status::Ok();
  }

  Status ParsePart(Description& description, std::vector<std::string>& declared) {
    const Token& keyword = Next();
    const Token& name_token = Peek();
    Result<std::string> name = ExpectWord("a part name");
    if (!name.ok()) return name.status();
    PartSpec* part = FindPart(description, *name);
    if (part == nullptr) {
      return ErrorAt(name_token, "unknown part '" + *name +
                                     "' (expected node, connection, neuron, global, input or "
                                     "effector)");
    }
    if (std::find(declared.begin(), declared.end(), *name) != declared.end()) {
      return ErrorAt(name_token, "part '" + *name + "' is declared twice");
    }
    declared.push_back(*name);
    part->line = keyword.line;
    if (Status s = Expect(TokenKind::kOpenBrace, "'{'"); !s.ok()) return s;
    if (Status s = ExpectEndOfLine(); !s.ok()) return s;

    std::vector<std::string> seen;  // part settings and fields, each at most once
    for (;;) {
      SkipBlankLines();
      if (AtEnd())
        return ErrorAt(Peek(), "part '" + *name + "' opened at line " +
                                   std::to_string(keyword.line) + " is not closed");
      const Token& item = Peek();
      if (item.kind == TokenKind::kCloseBrace) {
        Next();
        return Status::Ok();
      }
      if (item.kind != TokenKind::kWord) {
        return ErrorAt(item, "expected a part setting or a field, found " + Quote(item));
      }
      std::string key = item.text;
      bool is_field = key == "real" || key == "int" || key == "choice";
      if (!is_field) {
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
          return ErrorAt(item, "'" + key + "' appears twice in part '" + *name + "'");
        }
        seen.push_back(key);
      }
      Status s;
      if (key == "count") {
        s = ParseCount(*part);
      } else if (key == "limit") {
        s = ParsePartLimit(*part);
      } else if (key == "add" || key == "remove") {
        s = ParseStructuralRate(*part, key);
      } else if (key == "rate") {
        Next();
        double rate = 0;
        s = ParseRate(&rate);
        part->rate = rate;
      } else if (is_field) {
        s = ParseField(part->fields, "part '" + *name + "'", seen);
      } else if (key == "part") {
        s = ErrorAt(item, "parts cannot nest: close part '" + *name + "' with '}' first");
      } else if (key == "neuron") {
        s = ErrorAt(item, "neuron types are declared at the top level, not inside a part");
      } else {
        s = ErrorAt(item, "unknown keyword '" + key + "' in part '" + *name +
                              "' (expected count, limit, add, remove, rate, real, int or "
                              "choice)");
      }
      if (!s.ok()) return s;
      if (Status end = ExpectEndOfLine(); !end.ok()) return end;
    }
  }

  Status ParseCount(PartSpec& part) {
    const Token& keyword = Next();
    if (!HasCount(part)) {
      return ErrorAt(keyword, "part '" + part.name +
                                  "' has no count: every node has one effector per degree of "
                                  "freedom");
    }
    const Token& lo_token = Peek();
    Result<int64_t> lo = ExpectInteger("the smallest initial count");
    if (!lo.ok()) return lo.status();
    if (Status s = Expect(TokenKind::kDotDot, "'..'"); !s.ok()) return s;
    const Token& hi_token = Peek();
    Result<int64_t> hi = ExpectInteger("the largest initial count");
    if (!hi.ok()) return hi.status();
    const int64_t cap = HardLimit(part);
    if (*lo < MinCount(part)) {
      return ErrorAt(lo_token, "count " + lo_token.text + " of part '" + part.name +
                                   "' is below its minimum " + std::to_string(MinCount(part)));
    }
    if (*hi > cap) {
      return ErrorAt(hi_token, "count " + hi_token.text + " exceeds the hard limit of " +
                                   std::to_string(cap) + " for part '" + part.name + "'");
    }
    if (*lo > *hi) {
      return ErrorAt(lo_token, "count range " + lo_token.text + ".." + hi_token.text +
                                   " is empty (low end above high end)");
    }
    part.count_lo = static_cast<uint32_t>(*lo);
    part.count_hi = static_cast<uint32_t>(*hi);
    return Status::Ok();
  }

  Status ParsePartLimit(PartSpec& part) {
    const Token& keyword = Next();
    if (!HasCount(part)) {
      return ErrorAt(keyword, "part '" + part.name + "' has no limit: it has no count");
    }
    const Token& at = Peek();
    Result<int64_t> limit = ExpectInteger("the most elements one container may hold");
    if (!limit.ok()) return limit.status();
    const int64_t cap = HardLimit(part);
    if (*limit < std::max<int64_t>(1, MinCount(part)) || *limit > cap) {
      return ErrorAt(at, "limit " + at.text + " of part '" + part.name + "' is outside [" +
                             std::to_string(std::max<int64_t>(1, MinCount(part))) + ", " +
                             std::to_string(cap) + "]");
    }
    part.limit = static_cast<uint32_t>(*limit);
    return Status::Ok();
  }

  Status ParseStructuralRate(PartSpec& part, const std::string& key) {
    const Token& keyword = Next();
    if (!HasCount(part)) {
      return ErrorAt(keyword, "part '" + part.name + "' cannot " + key +
                                  " elements: every node has exactly one effector per DOF");
    }
    Result<double> rate = ExpectProbability(key + " rate");
    if (!rate.ok()) return rate.status();
    (key == "add" ? part.add_rate : part.remove_rate) = *rate;
    return Status::Ok();
  }

  // Parses one field line into the matching entry of `fields` (engine order).
  Status ParseField(std::vector<FieldSpec>& fields, const std::string& owner,
                    std::vector<std::string>& seen) {
    const Token& keyword = Next();
    const Token& name_token = Peek();
    Result<std::string> name = ExpectWord("a field name");
    if (!name.ok()) return name.status();
    auto it = std::find_if(fields.begin(), fields.end(),
                           [&](const FieldSpec& f) { return f.name == *name; });
    if (it == fields.end()) {
      std::string expected;
      for (const FieldSpec& f : fields) expected += (expected.empty() ? "" : ", ") + f.name;
      return ErrorAt(name_token, "unknown field '" + *name + "' in " + owner +
                                     (expected.empty() ? " (it has no fields)"
                                                       : " (expected one of: " + expected + ")"));
    }
    FieldSpec& field = *it;
    const std::string seen_key = "field " + *name;
    if (std::find(seen.begin(), seen.end(), seen_key) != seen.end()) {
      return ErrorAt(name_token, "field '" + *name + "' is declared twice in " + owner);
    }
    seen.push_back(seen_key);
    const FieldKind declared_kind = keyword.text == "real"  ? FieldKind::kReal
                                    : keyword.text == "int" ? FieldKind::kInt
                                                            : FieldKind::kChoice;
    if (declared_kind != field.kind) {
      return ErrorAt(keyword, "field '" + *name + "' is a " + KindName(field.kind) +
                                  " field, declared here as " + keyword.text);
    }
    field.line = keyword.line;

    if (field.kind == FieldKind::kChoice) {
      if (Status s = ParseOptions(field); !s.ok()) return s;
    } else {
      if (Status s = ParseRange(field); !s.ok()) return s;
      field.init = InitKind::kUniform;
    }
    bool has_init = false, has_mutate = false, has_rate = false;
    while (Peek().kind == TokenKind::kWord) {
      const Token& modifier = Peek();
      if (field.name == "scope" && (modifier.text == "mutate" || modifier.text == "rate")) {
        return ErrorAt(modifier,
                       "a reference (kind, scope, branch, index) mutates as one site "
                       "under the 'kind' field's mutate and rate; give them there");
      }
      if (modifier.text == "init" && !has_init && field.kind != FieldKind::kChoice) {
        has_init = true;
        if (Status s = ParseInit(field); !s.ok()) return s;
      } else if (modifier.text == "mutate" && !has_mutate) {
        has_mutate = true;
        if (Status s = ParseMutate(field); !s.ok()) return s;
      } else if (modifier.text == "rate" && !has_rate) {
        has_rate = true;
        Next();
        double rate = 0;
        if (Status s = ParseRate(&rate); !s.ok()) return s;
        field.rate = rate;
      } else if (modifier.text == "init" && field.kind == FieldKind::kChoice) {
        return ErrorAt(modifier, "a choice's initial distribution is its option weights");
      } else if (modifier.text == "init" || modifier.text == "mutate" || modifier.text == "rate") {
        return ErrorAt(modifier, "'" + modifier.text + "' appears twice for field '" + *name + "'");
      } else {
        return ErrorAt(modifier,
                       "expected 'init', 'mutate', 'rate' or the end of the line, "
                       "found " +
                           Quote(modifier));
      }
    }
    return CheckFieldValues(field, keyword);
  }

  Status ParseRange(FieldSpec& field) {
    const bool integer = field.kind == FieldKind::kInt;
    const Token& lo_token = Peek();
    double lo = 0, hi = 0;
    if (integer) {
      Result<int64_t> v = ExpectInteger("the low end of the range");
      if (!v.ok()) return v.status();
      lo = static_cast<double>(*v);
    } else {
      Result<double> v = ExpectNumber("the low end of the range");
      if (!v.ok()) return v.status();
      lo = *v;
    }
    if (Status s = Expect(TokenKind::kDotDot, "'..' between the ends of the range"); !s.ok()) {
      return s;
    }
    if (integer) {
      Result<int64_t> v = ExpectInteger("the high end of the range");
      if (!v.ok()) return v.status();
      hi = static_cast<double>(*v);
    } else {
      Result<double> v = ExpectNumber("the high end of the range");
      if (!v.ok()) return v.status();
      hi = *v;
    }
    if (lo > hi) {
      return ErrorAt(lo_token, "range of field '" + field.name + "' is empty (" + FormatDouble(lo) +
                                   " > " + FormatDouble(hi) + ")");
    }
    field.lo = lo;
    field.hi = hi;
    return Status::Ok();
  }

  Status ParseOptions(FieldSpec& field) {
    std::vector<double> weights(field.options.size(), 0.0);
    std::vector<bool> given(field.options.size(), false);
    bool any = false;
    while (Peek().kind == TokenKind::kWord && Peek().text != "mutate" && Peek().text != "rate" &&
           Peek().text != "init") {
      const Token& option = Next();
      auto it = std::find(field.options.begin(), field.options.end(), option.text);
      if (it == field.options.end()) {
        std::string expected;
        for (const std::string& o : field.options) expected += (expected.empty() ? "" : ", ") + o;
        return ErrorAt(option, "unknown option '" + option.text + "' for field '" + field.name +
                                   "' (expected " + expected + ")");
      }
      const size_t index = static_cast<size_t>(it - field.options.begin());
      if (given[index]) return ErrorAt(option, "option '" + option.text + "' is given twice");
      given[index] = true;
      if (Status s = Expect(TokenKind::kColon, "':' and the option's weight"); !s.ok()) return s;
      const Token& weight_token = Peek();
      Result<double> weight = ExpectNumber("the option's weight");
      if (!weight.ok()) return weight.status();
      if (*weight < 0) {
        return ErrorAt(weight_token, "weight " + weight_token.text + " is negative");
      }
      weights[index] = *weight;
      any = true;
    }
    if (!any) {
      return ErrorAt(Peek(), "field '" + field.name + "' needs at least one option:weight");
    }
    double total = 0;
    for (double w : weights) total += w;
    if (total <= 0) {
      return ErrorAt(Peek(), "the weights of field '" + field.name + "' sum to 0");
    }
    field.weights = std::move(weights);
    return Status::Ok();
  }

  Status ParseInit(FieldSpec& field) {
    Next();
    const Token& kind_token = Peek();
    Result<std::string> kind = ExpectWord("'uniform', 'normal MEAN SD' or 'value V'");
    if (!kind.ok()) return kind.status();
    if (*kind == "uniform") {
      field.init = InitKind::kUniform;
    } else if (*kind == "normal" && field.kind == FieldKind::kReal) {
      field.init = InitKind::kNormal;
      Result<double> mean = ExpectNumber("the mean");
      if (!mean.ok()) return mean.status();
      const Token& sd_token = Peek();
      Result<double> sd = ExpectNumber("the standard deviation");
      if (!sd.ok()) return sd.status();
      if (*sd < 0) return ErrorAt(sd_token, "standard deviation " + sd_token.text + " is negative");
      field.init_a = *mean;
      field.init_b = *sd;
    } else if (*kind == "value") {
      field.init = InitKind::kValue;
      const Token& value_token = Peek();
      if (field.kind == FieldKind::kInt) {
        Result<int64_t> value = ExpectInteger("the initial value");
        if (!value.ok()) return value.status();
        field.init_a = static_cast<double>(*value);
      } else {
        Result<double> value = ExpectNumber("the initial value");
        if (!value.ok()) return value.status();
        field.init_a = *value;
      }
      if (field.init_a < field.lo || field.init_a > field.hi) {
        return ErrorAt(value_token, "initial value " + value_token.text +
                                        " is outside the field's range " + FormatDouble(field.lo) +
                                        ".." + FormatDouble(field.hi));
      }
    } else {
      return ErrorAt(kind_token, "unknown initial distribution '" + *kind + "' (expected " +
                                     (field.kind == FieldKind::kInt ? "uniform or value"
                                                                    : "uniform, normal or value") +
                                     ")");
    }
    return Status::Ok();
  }

  Status ParseMutate(FieldSpec& field) {
    Next();
    const Token& kind_token = Peek();
    Result<std::string> kind = ExpectWord("a mutation kind");
    if (!kind.ok()) return kind.status();
    if (*kind == "resample") {
      field.mutate = MutateKind::kResample;
    } else if (*kind == "fixed") {
      field.mutate = MutateKind::kFixed;
    } else if (*kind == "gauss" && field.kind == FieldKind::kReal) {
      field.mutate = MutateKind::kGauss;
      const Token& sd_token = Peek();
      Result<double> sd = ExpectNumber("the step's standard deviation");
      if (!sd.ok()) return sd.status();
      if (*sd <= 0) return ErrorAt(sd_token, "gauss step " + sd_token.text + " must be positive");
      field.mutate_arg = *sd;
    } else if (*kind == "step" && field.kind == FieldKind::kInt) {
      field.mutate = MutateKind::kStep;
      const Token& step_token = Peek();
      Result<int64_t> step = ExpectInteger("the largest step");
      if (!step.ok()) return step.status();
      if (*step < 1 || *step > 1000000) {
        return ErrorAt(step_token, "step " + step_token.text + " is outside [1, 1000000]");
      }
      field.mutate_arg = static_cast<double>(*step);
    } else {
      const char* expected = field.kind == FieldKind::kReal  ? "resample, gauss SD or fixed"
                             : field.kind == FieldKind::kInt ? "resample, step N or fixed"
                                                             : "resample or fixed";
      return ErrorAt(kind_token, "mutation kind '" + *kind + "' does not apply to " +
                                     KindName(field.kind) + " field '" + field.name +
                                     "' (expected " + expected + ")");
    }
    return Status::Ok();
  }

  Status CheckFieldValues(const FieldSpec& field, const Token& at) const {
    Status s = CheckFieldRange(field);
    if (!s.ok()) return ErrorAt(at, s.message());
    return Status::Ok();
  }

  Status ParseController(Description& description) {
    const Token& keyword = Next();
    if (controller_line_ != 0) {
      return ErrorAt(keyword, "'controller' appears again (first at line " +
                                  std::to_string(controller_line_) + ")");
    }
    if (!description.neuron_types.empty()) {
      return ErrorAt(keyword, "'controller' comes before the 'neuron' lines it governs");
    }
    const Token& name_token = Peek();
    Result<std::string> name = ExpectWord("a controller name");
    if (!name.ok()) return name.status();
    if (!MayNameController(*name)) {
      return ErrorAt(name_token, "unknown controller '" + *name +
                                     "' (expected one of: " + ExpectedControllers() + ")");
    }
    description.controller = *name;
    controller_line_ = keyword.line;
    return Status::Ok();
  }

  Status ParseNeuronType(Description& description) {
    Next();
    const Token& name_token = Peek();
    Result<std::string> name = ExpectWord("a neuron type name");
    if (!name.ok()) return name.status();
    std::optional<NeuronType> type = NeuronTypeFromName(*name);
    if (!type) {
      std::string expected;
      for (const NeuronTypeInfo& info : AllNeuronTypes()) {
        expected += (expected.empty() ? "" : ", ") + std::string(info.name);
      }
      return ErrorAt(name_token,
                     "unknown neuron type '" + *name + "' (expected one of: " + expected + ")");
    }
    if (description.TypeSpec(*type) != nullptr) {
      return ErrorAt(name_token, "neuron type '" + *name + "' is declared twice");
    }
    // The neurons of the controller's family (a plugin's controller builds from a built-in's);
    // a controller no one added (a stored description read without its plugin) is not checked.
    const std::string_view family = NeuronFamily(description.controller);
    if (!family.empty() && Info(*type).controller != family) {
      return ErrorAt(
          name_token,
          "neuron type '" + *name + "' belongs to the " + std::string(Info(*type).controller) +
              " controller, but this description's controller is " + description.controller +
              (controller_line_ == 0 ? " (the default; say 'controller " +
                                           std::string(Info(*type).controller) + "' first)"
                                     : ""));
    }
    const Token& weight_token = Peek();
    Result<double> weight = ExpectNumber("the type's weight");
    if (!weight.ok()) return weight.status();
    if (*weight < 0) return ErrorAt(weight_token, "weight " + weight_token.text + " is negative");

    NeuronTypeSpec spec;
    spec.type = *type;
    spec.weight = *weight;
    for (std::string_view param : Info(*type).params) {
      FieldSpec f;
      f.name = std::string(param);
      f.kind = FieldKind::kReal;
      spec.params.push_back(f);
    }
    const std::string owner = "neuron type '" + *name + "'";
    std::vector<std::string> seen;
    if (Peek().kind == TokenKind::kOpenBrace) {
      const int open_line = Peek().line;
      Next();
      if (Status s = ExpectEndOfLine(); !s.ok()) return s;
      for (;;) {
        SkipBlankLines();
        if (AtEnd()) {
          return ErrorAt(Peek(),
                         owner + " opened at line " + std::to_string(open_line) + " is not closed");
        }
        const Token& item = Peek();
        if (item.kind == TokenKind::kCloseBrace) {
          Next();
          break;
        }
        if (!IsWord(item, "real")) {
          return ErrorAt(
              item, "expected a 'real' parameter of " + owner + " or '}', found " + Quote(item));
        }
        if (Status s = ParseField(spec.params, owner, seen); !s.ok()) return s;
        if (Status s = ExpectEndOfLine(); !s.ok()) return s;
      }
    }
    for (const FieldSpec& param : spec.params) {
      if (param.line == 0) {
        return ErrorAt(name_token, owner + " needs its parameter '" + param.name +
                                       "' declared: 'neuron " + *name + " W {' then 'real " +
                                       param.name + " LO..HI ...' lines and '}'");
      }
    }
    // Keep engine order so that iteration order never depends on the file's order.
    auto position = std::find_if(description.neuron_types.begin(), description.neuron_types.end(),
                                 [&](const NeuronTypeSpec& s) { return s.type > *type; });
    description.neuron_types.insert(position, std::move(spec));
    return Status::Ok();
  }

  Status CheckComplete(const Description& description,
                       const std::vector<std::string>& declared) const {
    for (const PartSpec* part : AllParts(description)) {
      if (std::find(declared.begin(), declared.end(), part->name) == declared.end()) {
        return Status::InvalidInput(std::string(source_) + ": part '" + part->name +
                                    "' is not declared");
      }
      for (const FieldSpec& field : part->fields) {
        if (field.line == 0) {
          return ErrorAtLine(
              part->line, "part '" + part->name + "' does not declare field '" + field.name + "'");
        }
      }
      if (Status s = CheckPartConsistency(*part); !s.ok())
        return ErrorAtLine(part->line, s.message());
    }
    double total = 0;
    for (const NeuronTypeSpec& spec : description.neuron_types) total += spec.weight;
    if (total <= 0) {
      return Status::InvalidInput(std::string(source_) +
                                  ": no neuron type has a positive weight (declare at least one "
                                  "with 'neuron TYPE WEIGHT')");
    }
    if (Status s = CheckCrossFieldRules(description); !s.ok()) {
      return Status::InvalidInput(std::string(source_) + ":" + s.message());
    }
    return Status::Ok();
  }

  static std::string KindName(FieldKind kind) {
    return kind == FieldKind::kReal ? "real" : kind == FieldKind::kInt ? "int" : "choice";
  }

  std::vector<Token> tokens_;
  std::string_view source_;
  size_t pos_ = 0;
  int controller_line_ = 0;  // where 'controller' was said (0: not said, the default)
};

}  // namespace

Result<Description> ParseDescription(std::string_view text, std::string_view source_name) {
  if (text.size() > limits::kMaxDescriptionBytes) {
    return Status::LimitExceeded(std::string(source_name) + ": " + std::to_string(text.size()) +
                                 " bytes exceeds the description size limit of " +
                                 std::to_string(limits::kMaxDescriptionBytes) + " bytes");
  }
  Result<std::vector<Token>> tokens = LexDescription(text, source_name);
  if (!tokens.ok()) return tokens.status();
  Parser parser(std::move(tokens).value(), source_name);
  return parser.Parse();
}

}  // namespace forage
