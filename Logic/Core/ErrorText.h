#pragma once
/// The one-line form of an error message, shared by the CLI's stderr and the Python module's
/// exceptions, so both say exactly the same.
#include <string>

namespace tv {

/// One line whatever the message holds: control characters (a newline in a file name, a
/// library's multi-line text) are escaped, so stderr carries exactly one line per error.
std::string oneLine(const std::string& text);

/// ITK's exceptions say "/usr/include/ITK-5.2/itkMatrix.h:270:\nITK ERROR: Class(0x…): what";
/// the user gets the what (and whatever our message put before it), not ITK's source lines.
std::string withoutSourceLocation(const std::string& text);

/// oneLine(withoutSourceLocation(text)): what the user reads.
inline std::string userMessage(const std::string& text) { return oneLine(withoutSourceLocation(text)); }

} // namespace tv
