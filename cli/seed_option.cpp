#include "cli/seed_option.hpp"

#include <charconv>
#include <string>

namespace herbert::cli {

void addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed) {
  const CLI::Validator exact_uint64(
      [](const std::string& text) {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool ok = !text.empty() && ec == std::errc() && end == text.data() + text.size();
        return ok ? std::string() : "expected a whole number from 0 to 2^64 - 1, got '" + text + "'";
      },
      "UINT");
  command.add_option("--seed", seed, "Trial seed (default: the scenario's seed)")->check(exact_uint64);
}

}  // namespace herbert::cli
