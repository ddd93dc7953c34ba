// stylefocus params: every parameter with type, default, range, slider, unit, what it redoes and
// help, as core prints it (sf/frame/params_reference.h).
#include <cstdio>

#include "cli_util.h"
#include "commands.h"
#include "sf/frame/params_reference.h"
#include "sf/style/style.h"

namespace sf::cli {

void addParamsCommand(CLI::App& app, int& exitCode) {
  auto* cmd = app.add_subcommand("params", "List every style parameter (from the one declaration table)");
  cmd->footer(
      "Examples:\n"
      "  stylefocus params\n"
      "  stylefocus params --markdown > docs/params.md\n"
      "  stylefocus params --style blueprint      (that style's values as JSON)");
  auto markdown = std::make_shared<bool>(false);
  auto styleName = std::make_shared<std::string>();
  cmd->add_flag("--markdown", *markdown, "Write a Markdown table (for docs)");
  cmd->add_option("--style", *styleName, "Print this style's complete JSON instead");
  cmd->callback([=, &exitCode] {
    if (Status st = applyCommonOptions(); !st.ok()) {
      exitCode = fail(st.error());
      return;
    }
    if (!styleName->empty()) {
      auto s = style::resolveStyle(*styleName);
      if (!s) {
        exitCode = fail(s.error());
        return;
      }
      std::fputs(style::styleToJson(*s).c_str(), stdout);
    } else {
      std::fputs((*markdown ? frame::paramsReferenceMarkdown() : frame::paramsReferenceText()).c_str(), stdout);
    }
    exitCode = 0;
  });
}

}  // namespace sf::cli
