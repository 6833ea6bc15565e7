#include "reconsim/model/NameSuggestion.h"

#include <algorithm>
#include <cctype>

namespace reconsim {

namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += "'" + names[i] + "'";
  }
  return text;
}

const char* kind_word(ModelNameKind kind) {
  switch (kind) {
    case ModelNameKind::Muscle:
      return "muscle";
    case ModelNameKind::Group:
      return "muscle group";
    case ModelNameKind::Coordinate:
      return "coordinate";
    case ModelNameKind::Segment:
      return "segment";
  }
  return "name";
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Three rows of the table: the one before the previous is needed for a swap.
  const std::size_t m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), row(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], before[j - 2] + 1);
      }
    }
    before.swap(previous);
    previous.swap(row);
  }
  return previous[m];
}

std::vector<std::string> closest_names(const std::string& name,
                                       const std::vector<std::string>& names,
                                       std::size_t at_most) {
  // Very long inputs are no typing slip; comparing them would only cost time.
  if (name.empty() || name.size() > 256) return {};
  const std::string wanted = lower(name);
  struct Candidate {
    std::size_t distance;
    std::size_t order;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].size() > 256) continue;
    const std::string candidate = lower(names[i]);
    const std::size_t distance = edit_distance(wanted, candidate);
    const std::size_t longer = std::max(name.size(), names[i].size());
    const std::size_t shorter = std::min(name.size(), names[i].size());
    // A slip of a few letters, or a name written out longer or shorter than the
    // model's abbreviation ("soleus" for SOL).
    const bool prefix = shorter >= 3 && (candidate.rfind(wanted, 0) == 0 ||
                                         wanted.rfind(candidate, 0) == 0);
    if ((distance <= std::max<std::size_t>(2, longer / 3) && distance < longer) || prefix) {
      candidates.push_back({distance, i});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  // Only the best: "TIBPST" suggests TIBPOST, not TIBANT as well.
  std::vector<std::string> closest;
  for (const Candidate& c : candidates) {
    if (closest.size() == at_most || c.distance > candidates.front().distance) break;
    if (std::find(closest.begin(), closest.end(), names[c.order]) == closest.end()) {
      closest.push_back(names[c.order]);
    }
  }
  return closest;
}

std::optional<std::string> same_but_for_case(const std::string& name,
                                             const std::vector<std::string>& names) {
  const std::string wanted = lower(name);
  for (const std::string& candidate : names) {
    if (candidate != name && lower(candidate) == wanted) return candidate;
  }
  return std::nullopt;
}

std::string unknown_name_message(const std::string& kind, const std::string& name,
                                 const std::vector<std::string>& names) {
  std::string message = "unknown " + kind + " '" + name + "'";
  if (const auto cased = same_but_for_case(name, names)) {
    return message + " (names are case-sensitive: did you mean '" + *cased + "'?)";
  }
  const std::vector<std::string> closest = closest_names(name, names);
  if (!closest.empty()) message += " (did you mean " + quoted_list(closest) + "?)";
  return message;
}

std::vector<std::string> model_names(const Model& model, ModelNameKind kind) {
  std::vector<std::string> names;
  switch (kind) {
    case ModelNameKind::Muscle:
      for (const Muscle& m : model.muscles) names.push_back(m.name);
      break;
    case ModelNameKind::Group:
      for (const MuscleGroup& g : model.groups) names.push_back(g.name);
      break;
    case ModelNameKind::Coordinate:
      for (const Coordinate& c : model.coordinates) names.push_back(c.name);
      break;
    case ModelNameKind::Segment:
      for (const Segment& s : model.segments) names.push_back(s.name);
      break;
  }
  return names;
}

std::string unknown_name_message(const Model& model, ModelNameKind kind,
                                 const std::string& name) {
  return unknown_name_message(kind_word(kind), name, model_names(model, kind));
}

}  // namespace reconsim
