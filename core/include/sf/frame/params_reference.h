// The reference of every parameter a user can set: the stylized-focus style (SF_STYLE_PARAMS),
// the composition styles (compose/styles.h) and the built-in style names, as `stylefocus params`
// prints it and docs/params.md holds it (sf/base/params_doc.h prints the tables).
#pragma once

#include <string>

namespace sf::frame {

// The whole page of docs/params.md.
std::string paramsReferenceMarkdown();
// The same as plain text, for a terminal.
std::string paramsReferenceText();

}  // namespace sf::frame
