#pragma once
// The About box's text: version, what RailFlex is, and every library it links with its licence.
#include <QString>

namespace railflex::widgets {

QString aboutText();

}  // namespace railflex::widgets
