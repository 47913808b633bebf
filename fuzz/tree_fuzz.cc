// HHEd tree files (ST/LT; hhed-cluster writes them, mlpg reads them). Accepted trees write back
// in a form that reads the same.
#include "fuzz_input.h"
#include "glossa/tree/decision_tree.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tree::TreeSet trees;
  if (!fuzz::accepts([&] { trees = tree::parse_trees(fuzz::as_text(data, size), "input"); })) return 0;
  const std::string once = tree::format_trees(trees);
  tree::TreeSet again;
  fuzz::require(fuzz::accepts([&] { again = tree::parse_trees(once, "formatted"); }), "formatted trees read back");
  fuzz::require(tree::format_trees(again) == once, "tree round trip");
  return 0;
}
