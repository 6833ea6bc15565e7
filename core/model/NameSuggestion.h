// "Did you mean ...?" for a name the model does not have: the closest names by
// edit distance, and a note when only the case differs (names are case-sensitive:
// 'soleus' is not 'SOLEUS'). Every place that reports an unknown muscle, group,
// coordinate or segment to a user (the Lua API, the command line, the plots,
// surgery operations) builds its message here, so they all read alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"

namespace reconsim {

// The edits that turn `a` into `b`: inserting, deleting or changing a letter, or
// swapping two neighbours ("corod" is one edit from "coord"). Used for names here
// and for the keys of Lua tables (script/LuaTableKeys.h).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The names closest to `name` (edit distance, ignoring case): those at the
// smallest distance, in list order, at most `at_most` of them. A name is a
// candidate when it is a slip away (at most a third of the longer name's letters,
// and at least 2) or when one name begins with the other ("soleus" and SOL).
std::vector<std::string> closest_names(const std::string& name,
                                       const std::vector<std::string>& names,
                                       std::size_t at_most = 3);

// The one name that equals `name` but for case, if there is one.
std::optional<std::string> same_but_for_case(const std::string& name,
                                             const std::vector<std::string>& names);

// "unknown KIND 'NAME'", with " (did you mean 'A' or 'B'?)" or
// " (names are case-sensitive: did you mean 'A'?)" when there is something to suggest.
std::string unknown_name_message(const std::string& kind, const std::string& name,
                                 const std::vector<std::string>& names);

enum class ModelNameKind { Muscle, Group, Coordinate, Segment };

// The names of that kind in the model, in model order.
std::vector<std::string> model_names(const Model& model, ModelNameKind kind);

// unknown_name_message for a model's names: "unknown muscle 'soleus' (names are
// case-sensitive: did you mean 'SOLEUS'?)", "unknown muscle group 'hamstring' ...".
std::string unknown_name_message(const Model& model, ModelNameKind kind,
                                 const std::string& name);

}  // namespace reconsim
