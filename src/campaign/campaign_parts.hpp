/// @file
/// What the parts of the campaign code share (private to src/campaign): variations.cpp (seeds,
/// shards, the draws and their ranges), runner.cpp (the thread pool), kpi_io.cpp (the KPI
/// table's CSV), outputs.cpp (the campaign summary, the manifest, writing and merging shards).
#pragma once

#include <limits>
#include <string>

#include "auvlos/sim/campaign/campaign.hpp"

namespace auvlos::sim::campaign_detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The campaign's run count and variation ranges are usable. @throws CampaignError naming the
/// first that is not (variations.cpp)
void requireValid(const CampaignConfig& c);

/// "K/N" (variations.cpp).
std::string shardText(const Shard& s);

/// Round every number of a row to what the CSV keeps (kpi_io.cpp).
KpiRow kept(KpiRow row);

}  // namespace auvlos::sim::campaign_detail
