// SPDX-License-Identifier: Apache-2.0
// `noisefarm completion bash`: a bash completion script made from the command line's own
// definition (subcommands and their options, as --help lists them), the noise registry (for
// --noise) and the job schema (for --set TABLE.KEY=VALUE), so it cannot drift from the program.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>

#include "commands/commands.h"
#include "noisefarm/job.h"
#include "noisefarm/noise_registry.h"
#include "noisefarm/version.h"

namespace noisefarm::cli {
namespace {

// The long and short option names of `app`, as typed.
std::vector<std::string> optionWords(const CLI::App& app) {
  std::vector<std::string> words;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_positional()) continue;
    for (const std::string& name : option->get_lnames()) words.push_back("--" + name);
    for (const std::string& name : option->get_snames()) words.push_back("-" + name);
  }
  return words;
}

// Every subcommand path below `app` ("render", "farm slurm") with its option and subcommand
// words, depth first.
void collectCommands(const CLI::App& app, const std::string& path,
                     std::vector<std::pair<std::string, std::vector<std::string>>>& out) {
  std::vector<std::string> words = optionWords(app);
  for (const CLI::App* sub : namedSubcommands(app)) words.push_back(sub->get_name());
  out.emplace_back(path, words);
  for (const CLI::App* sub : namedSubcommands(app)) {
    collectCommands(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
  }
}

// --set's words: "table.key=" for every key, and "table.key=choice" for each choice.
std::vector<std::string> jobKeyWords() {
  std::set<std::string> words;
  for (const SchemaSection& section : schemaSections()) {
    for (const KeySpec& key : section.keys) {
      const std::string path = section.table + "." + key.name + "=";
      words.insert(path);
      for (const std::string& choice : key.choices) words.insert(path + choice);
    }
  }
  return {words.begin(), words.end()};
}

// For each subcommand path, the bash `case` that extends it by the word naming a subcommand.
std::string pathCases(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& commands) {
  std::string text;
  for (const auto& [path, words] : commands) {
    const std::string prefix = path.empty() ? "" : path + " ";
    std::vector<std::string> subs;
    for (const auto& [other, other_words] : commands) {
      if (other.size() > prefix.size() && other.starts_with(prefix) &&
          other.find(' ', prefix.size()) == std::string::npos) {
        subs.push_back(other.substr(prefix.size()));
      }
    }
    if (subs.empty()) continue;
    text += fmt::format("      \"{}\") case $word in {}) path=\"{}$word\" ;; esac ;;\n", path,
                        fmt::join(subs, "|"), prefix);
  }
  return text;
}

std::string bashScript(const CLI::App& root) {
  std::vector<std::pair<std::string, std::vector<std::string>>> commands;
  collectCommands(root, "", commands);
  std::string cases;
  for (const auto& [path, words] : commands) {
    cases += fmt::format("    \"{}\") words=\"{}\" ;;\n", path, fmt::join(words, " "));
  }
  std::vector<std::string> noises;
  for (const NoiseInfo& noise : noiseRegistry()) noises.push_back(noise.name);
  return fmt::format(
      R"bash(# bash completion for noisefarm, made by `noisefarm completion bash` (noisefarm {version}).
# Install: noisefarm completion bash > ~/.local/share/bash-completion/completions/noisefarm
_noisefarm() {{
  # Bash splits words at '=' and ':' (COMP_WORDBREAKS): TABLE.KEY=VALUE arrives as three words
  # and a device id as three. The whole word is joined back here, with or without
  # bash-completion, and what readline replaces is only the piece after the last break: the
  # completions lose what comes before it.
  local i=$COMP_CWORD word=${{COMP_WORDS[COMP_CWORD]}}
  local cur=$word
  while ((i > 1)) && [[ ${{COMP_WORDS[i-1]}} == [=:] || $cur == [=:]* ]]; do
    cur=${{COMP_WORDS[i-1]}}$cur
    ((i--))
  done
  local prev=${{COMP_WORDS[i-1]}}
  [[ $word == [=:] ]] && word=""
  local before=${{cur%"$word"}}
  local values=""
  case $prev in
    --noise) values="{noises}" ;;
    --set) values="{keys}" ;;
    --device)
      values=$(noisefarm devices --json 2> /dev/null | sed -n 's/.*"id": "\([^"]*\)".*/\1/p') ;;
    --devices) values="cpu gpu all" ;;
  esac
  if [[ -n $values ]]; then
    COMPREPLY=($(compgen -W "$values" -- "$cur"))
    # A key alone ("pattern.octaves=") waits for its value.
    [[ ${{#COMPREPLY[@]}} -eq 1 && ${{COMPREPLY[0]}} == *= ]] && compopt -o nospace 2> /dev/null
    # What readline replaces, without what it keeps (nothing left: the key already typed).
    local reply=() r
    for r in "${{COMPREPLY[@]}}"; do [[ -n ${{r#"$before"}} ]] && reply+=("${{r#"$before"}}"); done
    COMPREPLY=("${{reply[@]}}")
    return
  fi
  # The subcommand path typed so far: the words that name subcommands.
  local path="" word i
  for ((i = 1; i < COMP_CWORD; i++)); do
    word=${{COMP_WORDS[i]}}
    case "$path" in
{path_cases}    esac
  done
  local words=""
  case "$path" in
{cases}  esac
  if [[ $cur == -* || -z $path ]]; then
    COMPREPLY=($(compgen -W "$words" -- "$cur"))
  else
    COMPREPLY=($(compgen -W "$words" -- "$cur") $(compgen -f -- "$cur"))
  fi
}}
complete -F _noisefarm noisefarm
)bash",
      fmt::arg("version", kVersion), fmt::arg("noises", fmt::join(noises, " ")),
      fmt::arg("keys", fmt::join(jobKeyWords(), " ")), fmt::arg("cases", cases),
      fmt::arg("path_cases", pathCases(commands)));
}

}  // namespace

Command addCompletionCommand(CLI::App& parent, const GlobalOptions&) {
  auto shell = std::make_shared<std::string>();
  CLI::App* app = parent.add_subcommand(
      "completion", "Print a shell completion script: subcommands, options, noises, job keys");
  app->add_option("shell", *shell, "the shell (bash)")->required()->check(CLI::IsMember({"bash"}));
  app->footer(
      "\nExamples:\n"
      "  source <(noisefarm completion bash)      in this shell\n"
      "  noisefarm completion bash > ~/.local/share/bash-completion/completions/noisefarm\n"
      "The Debian package installs it for every user.");
  return {app, [&parent, shell] {  // `shell` holds the option's value while it parses
            fmt::print("{}", bashScript(parent));
            return 0;
          }};
}

}  // namespace noisefarm::cli
