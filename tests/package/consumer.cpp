// Uses the installed headers and library: a parameter check must throw the typed error.
#include <cstdio>

#include "core/error.hpp"
#include "core/validate.hpp"

int main() {
  try {
    wp::core::require_positive("radius", -1.0);
  } catch (const wp::core::ParameterError& e) {
    std::printf("consumer ok: %s\n", e.what());
    return 0;
  }
  return 1;
}
