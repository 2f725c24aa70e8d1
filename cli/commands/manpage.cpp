// SPDX-License-Identifier: Apache-2.0
// `noisefarm manpage`: noisefarm(1) in roff, made from the command line's own definition (every
// subcommand's description, options and examples, as --help prints them), so the installed man
// page says what the program does. The build installs its output (cmake/Install.cmake).
#include <fmt/format.h>

#include <sstream>

#include "commands/commands.h"
#include "noisefarm/environment.h"
#include "noisefarm/error.h"
#include "noisefarm/version.h"

namespace noisefarm::cli {
namespace {

// Text as roff reads it: a backslash escaped, and a line starting with '.' or '\'' not taken
// for a request.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
    line_start = c == '\n';
  }
  return out;
}

// "-v, --verbose N": an option's names and argument, as --help shows them.
std::string optionSynopsis(const CLI::Option& option) {
  std::string names;
  for (const std::string& name : option.get_snames()) names += (names.empty() ? "-" : ", -") + name;
  for (const std::string& name : option.get_lnames()) {
    names += (names.empty() ? "--" : ", --") + name;
  }
  if (option.get_positional()) names = option.get_name();
  if (option.get_type_size() != 0 && !option.get_type_name().empty() && !option.get_positional()) {
    names += " " + option.get_type_name();
  }
  return names;
}

void writeOptions(std::ostream& out, const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_lnames() == std::vector<std::string>{"help"}) continue;
    out << ".TP\n.B " << roff(optionSynopsis(*option)) << "\n"
        << roff(option->get_description()) << "\n";
  }
}

// A subcommand (and the ones below it): its synopsis, description, options and footer.
void writeCommand(std::ostream& out, const CLI::App& app, const std::string& path) {
  out << ".SS \"noisefarm " << path << "\"\n" << roff(app.get_description()) << "\n";
  writeOptions(out, app);
  const std::string footer = app.get_footer();
  if (!footer.empty()) out << ".PP\n.nf\n" << roff(footer) << "\n.fi\n";
  for (const CLI::App* sub : namedSubcommands(app)) {
    writeCommand(out, *sub, path + " " + sub->get_name());
  }
}

std::string manPage(const CLI::App& root) {
  // The root's description begins "noisefarm <version>: ", which NAME and .TH say already.
  std::string summary = root.get_description();
  summary.erase(0, summary.find(": ") == std::string::npos ? 0 : summary.find(": ") + 2);
  std::ostringstream out;
  out << R"(.\" noisefarm(1), made by `noisefarm manpage` from the program's own --help.)"
      << "\n"
      << R"(.TH NOISEFARM 1 "" "noisefarm )" << kVersion << R"(" "User Commands")"
      << "\n"
      << ".SH NAME\nnoisefarm \\- " << roff(summary) << "\n"
      << ".SH SYNOPSIS\n.B noisefarm\n[\\fIGLOBAL OPTIONS\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR]\n"
      << ".SH GLOBAL OPTIONS\n";
  writeOptions(out, root);
  out << ".SH COMMANDS\n";
  for (const CLI::App* sub : namedSubcommands(root)) {
    writeCommand(out, *sub, sub->get_name());
  }
  out << ".SH EXIT STATUS\n.nf\n"
      << roff(exitCodesText()) << ".fi\n"
      << ".SH ENVIRONMENT\n.nf\n"
      << roff(entriesText(environmentVariables())) << ".fi\n"
      << ".SH FILES\n.nf\n"
      << roff(entriesText(keptFiles())) << ".fi\n"
      << ".SH NOTES\n.nf\n"
      << roff(rootFooter(/*sections=*/false)) << "\n.fi\n"
      << ".SH SEE ALSO\nThe documentation under docs/ in the source tree: jobs.md (every job key, "
         "also `noisefarm schema`), patterns.md, noise.md, farm.md, performance.md.\n";
  return out.str();
}

}  // namespace

Command addManpageCommand(CLI::App& parent, const GlobalOptions&) {
  CLI::App* app = parent.add_subcommand("manpage", "Print noisefarm(1), the manual page, in roff");
  app->footer("\nExamples:\n  noisefarm manpage | man -l -\n");
  return {app, [&parent] {
            fmt::print("{}", manPage(parent));
            return 0;
          }};
}

}  // namespace noisefarm::cli
