// SPDX-License-Identifier: Apache-2.0
// `noisefarm schema`: every job key with its type, default and allowed values, from the same
// tables the validator uses (docs/jobs.md is this command's Markdown output).
#include <fmt/format.h>

#include "commands/commands.h"
#include "noisefarm/fractal_registry.h"
#include "noisefarm/job.h"
#include "noisefarm/material_registry.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/pattern.h"

namespace noisefarm::cli {
namespace {

std::string defaultText(const KeySpec& key) {
  if (key.required) return "required";
  return toTomlLiteral(key.default_value);
}

// Markdown table cells cannot hold a bare '|'.
std::string cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) {
    text.replace(at, 1, "\\|");
  }
  return text;
}

void printTable(const std::string& title, const std::vector<KeySpec>& keys, bool markdown) {
  if (markdown) {
    fmt::print("## {}\n\n| key | default | allowed | meaning |\n|---|---|---|---|\n", title);
    for (const KeySpec& key : keys) {
      fmt::print("| `{}` | `{}` | {} | {} |\n", key.name, defaultText(key), cell(key.allowedText()),
                 cell(key.summary));
    }
    fmt::print("\n");
    return;
  }
  fmt::print("{}\n", title);
  for (const KeySpec& key : keys) {
    fmt::print("  {:<12} {:<22} {}\n  {:<12} {:<22} allowed: {}\n", key.name, defaultText(key),
               key.summary, "", "", key.allowedText());
  }
  fmt::print("\n");
}

}  // namespace

Command addSchemaCommand(CLI::App& parent, const GlobalOptions&) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand("schema", "List every job key, its default and its values");
  app->add_flag("--markdown", *markdown, "print Markdown tables (as in docs/jobs.md)");
  return {app, [markdown] {
            for (const SchemaSection& section : schemaSections()) {
              printTable(section.title, section.keys, *markdown);
            }
            return 0;
          }};
}

}  // namespace noisefarm::cli
