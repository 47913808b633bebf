// Contour stacks (mrcontour2mesh's input, mesh2contours' output). Accepted stacks write back in
// a form that reads the same.
#include "fuzz_input.h"
#include "glossa/mesh/contour_stack.h"

using namespace glossa;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mesh::ContourStack stack;
  if (!fuzz::accepts([&] { stack = mesh::parse_contours(fuzz::as_text(data, size), "input"); })) return 0;
  const std::string once = mesh::format_contours(stack);
  mesh::ContourStack again;
  fuzz::require(fuzz::accepts([&] { again = mesh::parse_contours(once, "formatted"); }), "formatted stack reads back");
  fuzz::require(mesh::format_contours(again) == once, "contour round trip");
  return 0;
}
