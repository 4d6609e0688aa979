#include "app/run/evaluation_table.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace cellguard::run {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The cells of a Markdown table row, trimmed.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row);
  std::string c;
  std::getline(in, c, '|');  // before the first bar
  while (std::getline(in, c, '|')) {
    const auto a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
  }
  return out;
}

EvaluationRow row(const std::string& name, std::optional<int> contacts,
                  std::optional<double> min_after_halt) {
  EvaluationRow r{name, "closed_loop", {}};
  TruthMetrics t;
  t.contacts = contacts;
  t.min_distance_after_halt = min_after_halt;
  r.summary.truth = t;
  return r;
}

TEST(EvaluationTableTest, HasContactsAndMinDistanceAfterHaltColumns) {
  const auto table = lines(
      markdownTable({row("a", 2, 0.0), row("b", 0, 0.1234), row("c", std::nullopt, std::nullopt),
                     row("d", 0, std::numeric_limits<double>::infinity())}));
  ASSERT_EQ(table.size(), 6u);
  const auto header = cells(table[0]);
  ASSERT_EQ(header.size(), 14u);
  EXPECT_EQ(cells(table[1]).size(), header.size());
  size_t contacts = 0, distance = 0;
  for (size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "contacts") contacts = k;
    if (header[k] == "min distance after halt [m]") distance = k;
  }
  ASSERT_GT(contacts, 0u);
  ASSERT_GT(distance, 0u);
  EXPECT_EQ(cells(table[2])[contacts], "2");
  EXPECT_EQ(cells(table[2])[distance], "0.000");
  EXPECT_EQ(cells(table[3])[contacts], "0");
  EXPECT_EQ(cells(table[3])[distance], "0.123");
  EXPECT_EQ(cells(table[4])[contacts], "-");  // no 3-D truth
  EXPECT_EQ(cells(table[4])[distance], "-");
  EXPECT_EQ(cells(table[5])[distance], "none");  // halts, but nobody in the cell after them
}

TEST(EvaluationTableTest, JsonCarriesTheContactFigures) {
  EvaluationRow r = row("a", 3, 0.05);
  r.summary.truth->contact_at = {10, 20, 30};
  r.summary.truth->distance_after_halt = {0.05, std::numeric_limits<double>::infinity()};
  const auto j = evaluationJson({r, row("b", std::nullopt, std::nullopt)});
  const auto& truth = j["scenarios"][0]["summary"]["truth"];
  EXPECT_EQ(truth["contacts"], 3);
  EXPECT_EQ(truth["contact_at_frames"], nlohmann::json::array({10, 20, 30}));
  EXPECT_DOUBLE_EQ(truth["min_distance_after_halt_m"].get<double>(), 0.05);
  EXPECT_TRUE(truth["distance_after_each_halt_m"][1].is_null());
  EXPECT_FALSE(j["scenarios"][1]["summary"]["truth"].contains("contacts"));
}

}  // namespace
}  // namespace cellguard::run
