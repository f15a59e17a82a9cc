#include "dancepro/view/feedback.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "dancepro/io/error.hpp"
#include "dancepro/view/limbs.hpp"

namespace dancepro::view {
namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;  // keeps keys in the documented order

// Checks one file's values, naming each by its path in the document ("beats[2].time_s").
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(source_, where + ": " + what);
  }

  // `object` must be an object with exactly `keys`.
  void expect_keys(const json& object, const std::string& where, std::initializer_list<const char*> keys) const {
    if (!object.is_object()) fail(where, "expected an object, got " + type_of(object));
    for (const char* key : keys)
      if (!object.contains(key)) fail(where, std::string("missing key '") + key + "'");
    for (const auto& item : object.items())
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return item.key() == k; }))
        fail(where, "unknown key '" + item.key() + "'");
  }

  const json& array(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, "expected a list, got " + type_of(value));
    return value;
  }

  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "expected a number, got " + type_of(value));
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(where, "the number is not finite");
    return v;
  }

  std::optional<double> number_or_null(const json& value, const std::string& where) const {
    if (value.is_null()) return std::nullopt;
    if (!value.is_number()) fail(where, "expected a number or null, got " + type_of(value));
    return number(value, where);
  }

  std::string text(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "expected a string, got " + type_of(value));
    if (value.get_ref<const std::string&>().empty()) fail(where, "must not be empty");
    return value.get<std::string>();
  }

  void at_least(double v, double low, const std::string& where) const {
    if (v < low) fail(where, format(v) + " is below " + format(low));
  }
  void positive(std::optional<double> v, const std::string& where) const {
    if (v && *v <= 0) fail(where, format(*v) + " must be > 0");
  }

 private:
  static std::string type_of(const json& value) {
    if (value.is_number()) return "a number";
    if (value.is_null()) return "null";
    if (value.is_array()) return "a list";
    if (value.is_object()) return "an object";
    return std::string("a ") + value.type_name();  // "a string", "a boolean"
  }
  static std::string format(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }

  std::string source_;
};

TimingSummary read_summary(const Checker& check, const json& value, const std::string& where) {
  check.expect_keys(value, where, {"mean_abs_ms", "within_50ms"});
  TimingSummary summary;
  summary.mean_abs_ms = check.number_or_null(value["mean_abs_ms"], where + ".mean_abs_ms");
  if (summary.mean_abs_ms) check.at_least(*summary.mean_abs_ms, 0, where + ".mean_abs_ms");
  summary.within_50ms = check.number_or_null(value["within_50ms"], where + ".within_50ms");
  if (summary.within_50ms && (*summary.within_50ms < 0 || *summary.within_50ms > 1))
    check.fail(where + ".within_50ms", "a share must lie in [0, 1]");
  return summary;
}

// start_s and end_s of `value`, checked: 0 ≤ start ≤ end.
std::pair<double, double> read_span(const Checker& check, const json& value, const std::string& where) {
  const double start = check.number(value["start_s"], where + ".start_s");
  const double end = check.number(value["end_s"], where + ".end_s");
  check.at_least(start, 0, where + ".start_s");
  if (end < start) check.fail(where, "end_s comes before start_s");
  return {start, end};
}

Feedback read_document(const Checker& check, const json& root) {
  check.expect_keys(root, "feedback",
                    {"schema", "version", "fps", "duration_s", "beats", "summary", "worst_passages", "limbs"});
  if (!root["schema"].is_string() || root["schema"].get<std::string>() != kFeedbackSchema)
    check.fail("schema", root["schema"].dump() + " is not \"" + std::string(kFeedbackSchema) + "\"");
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != kFeedbackVersion)
    check.fail("version", root["version"].dump() + " is not supported (expected " +
                              std::to_string(kFeedbackVersion) + ")");
  Feedback feedback;
  feedback.fps = check.number(root["fps"], "fps");
  if (feedback.fps <= 0) check.fail("fps", "must be > 0");
  feedback.duration_s = check.number(root["duration_s"], "duration_s");
  check.at_least(feedback.duration_s, 0, "duration_s");

  const json& beats = check.array(root["beats"], "beats");
  for (std::size_t i = 0; i < beats.size(); ++i) {
    const std::string where = "beats[" + std::to_string(i) + "]";
    check.expect_keys(beats[i], where, {"time_s", "offset_ms_before", "offset_ms_after"});
    FeedbackBeat beat;
    beat.time_s = check.number(beats[i]["time_s"], where + ".time_s");
    check.at_least(beat.time_s, 0, where + ".time_s");
    if (!feedback.beats.empty() && beat.time_s < feedback.beats.back().time_s)
      check.fail(where + ".time_s", "beats must come in time order");
    beat.offset_ms_before = check.number_or_null(beats[i]["offset_ms_before"], where + ".offset_ms_before");
    beat.offset_ms_after = check.number_or_null(beats[i]["offset_ms_after"], where + ".offset_ms_after");
    feedback.beats.push_back(beat);
  }

  check.expect_keys(root["summary"], "summary", {"before", "after"});
  feedback.before = read_summary(check, root["summary"]["before"], "summary.before");
  feedback.after = read_summary(check, root["summary"]["after"], "summary.after");

  const json& passages = check.array(root["worst_passages"], "worst_passages");
  for (std::size_t i = 0; i < passages.size(); ++i) {
    const std::string where = "worst_passages[" + std::to_string(i) + "]";
    check.expect_keys(passages[i], where, {"start_s", "end_s", "mean_abs_offset_ms"});
    WorstPassage passage;
    std::tie(passage.start_s, passage.end_s) = read_span(check, passages[i], where);
    passage.mean_abs_offset_ms = check.number(passages[i]["mean_abs_offset_ms"], where + ".mean_abs_offset_ms");
    check.at_least(passage.mean_abs_offset_ms, 0, where + ".mean_abs_offset_ms");
    feedback.worst_passages.push_back(passage);
  }

  const json& limbs = check.array(root["limbs"], "limbs");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < limbs.size(); ++i) {
    const std::string where = "limbs[" + std::to_string(i) + "]";
    check.expect_keys(limbs[i], where, {"limb", "label", "ratio", "intervals"});
    LimbAmplitude limb;
    limb.limb = check.text(limbs[i]["limb"], where + ".limb");
    if (limb_index(limb.limb) < 0)
      check.fail(where + ".limb", "'" + limb.limb + "' is not one of left_arm, right_arm, left_leg, right_leg, spine_head");
    if (!seen.insert(limb.limb).second) check.fail(where + ".limb", "'" + limb.limb + "' comes twice");
    limb.label = check.text(limbs[i]["label"], where + ".label");
    limb.ratio = check.number_or_null(limbs[i]["ratio"], where + ".ratio");
    check.positive(limb.ratio, where + ".ratio");
    const json& intervals = check.array(limbs[i]["intervals"], where + ".intervals");
    for (std::size_t k = 0; k < intervals.size(); ++k) {
      const std::string at = where + ".intervals[" + std::to_string(k) + "]";
      check.expect_keys(intervals[k], at, {"start_s", "end_s", "ratio"});
      LimbInterval interval;
      std::tie(interval.start_s, interval.end_s) = read_span(check, intervals[k], at);
      interval.ratio = check.number_or_null(intervals[k]["ratio"], at + ".ratio");
      check.positive(interval.ratio, at + ".ratio");
      limb.intervals.push_back(interval);
    }
    feedback.limbs.push_back(std::move(limb));
  }
  return feedback;
}

// The 1-based line of byte `offset` of `text`.
long line_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

ordered optional_json(const std::optional<double>& v) { return v ? ordered(*v) : ordered(nullptr); }

ordered summary_json(const TimingSummary& s) {
  ordered out = ordered::object();
  out["mean_abs_ms"] = optional_json(s.mean_abs_ms);
  out["within_50ms"] = optional_json(s.within_50ms);
  return out;
}

}  // namespace

Feedback parse_feedback(std::string_view text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    throw Error(source, line_of(text, e.byte > 0 ? e.byte - 1 : 0), "not valid JSON");
  }
  return read_document(Checker(source), root);
}

Feedback read_feedback(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open the feedback file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_feedback(text.str(), path.string());
}

std::string format_feedback(const Feedback& feedback) {
  ordered root;
  root["schema"] = std::string(kFeedbackSchema);
  root["version"] = kFeedbackVersion;
  root["fps"] = feedback.fps;
  root["duration_s"] = feedback.duration_s;
  root["beats"] = ordered::array();
  for (const FeedbackBeat& b : feedback.beats)
    root["beats"].push_back({{"time_s", b.time_s},
                             {"offset_ms_before", optional_json(b.offset_ms_before)},
                             {"offset_ms_after", optional_json(b.offset_ms_after)}});
  root["summary"]["before"] = summary_json(feedback.before);
  root["summary"]["after"] = summary_json(feedback.after);
  root["worst_passages"] = ordered::array();
  for (const WorstPassage& p : feedback.worst_passages)
    root["worst_passages"].push_back({{"start_s", p.start_s}, {"end_s", p.end_s}, {"mean_abs_offset_ms", p.mean_abs_offset_ms}});
  root["limbs"] = ordered::array();
  for (const LimbAmplitude& limb : feedback.limbs) {
    ordered intervals = ordered::array();
    for (const LimbInterval& i : limb.intervals)
      intervals.push_back({{"start_s", i.start_s}, {"end_s", i.end_s}, {"ratio", optional_json(i.ratio)}});
    root["limbs"].push_back(
        {{"limb", limb.limb}, {"label", limb.label}, {"ratio", optional_json(limb.ratio)}, {"intervals", intervals}});
  }
  return root.dump();
}

}  // namespace dancepro::view
