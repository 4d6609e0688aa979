// Fuzzes the OctoMap `.bt` background (--background FILE): BackgroundModel::load()
// (perception/background_model.cpp) on a small grid whose cell size the seeds share, expecting
// the identity the file itself carries (the seeds carry one), so that the fuzzer gets past the
// identity check into OctoMap's reader.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "perception/background_model.hpp"
#include "tests/fuzz/fuzz_background_grid.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

CELLGUARD_FUZZ_TARGET(background_bt) {
  using namespace cellguard;
  const auto path = fuzz::scratchFile("background.bt", data, size);
  const geometry::WorkspaceGrid grid(fuzz::backgroundGrid());
  try {
    const std::string identity = perception::BackgroundModel::savedIdentity(path);
    const auto model = perception::BackgroundModel::load(path, grid, fuzz::kTableHeight,
                                                         fuzz::kMaxHeight, identity);
    if (model.heights().size() != static_cast<size_t>(grid.size())) std::abort();
  } catch (const std::runtime_error& e) {
    // The documented failure names the file.
    if (std::string(e.what()).find(path.string()) == std::string::npos) std::abort();
  }
  return 0;
}
