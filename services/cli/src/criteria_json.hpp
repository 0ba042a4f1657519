#pragma once

#include <nlohmann/json.hpp>

#include <crashsweep/criteria/head_channel.hpp>

namespace crashsweep::cli {

/// The head criteria under their DESIGN 3.1 keys (peak_g, a3ms_g, hic15 {value,t1,t2}, ...),
/// added to `json`.
void add_head_criteria(nlohmann::ordered_json& json, const criteria::HeadChannelCriteria& head);

}  // namespace crashsweep::cli
