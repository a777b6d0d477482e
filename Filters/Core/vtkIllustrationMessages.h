// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkIllustrationMessages.h
 * @brief  VTK's error and warning texts as one line a user can read.
 *
 * vtkErrorMacro and vtkWarningMacro format a message as "ERROR: In FILE, line N\n
 * CLASS (0xADDRESS): TEXT\n\n". MessageText() keeps TEXT: the last non-empty line, without
 * the "CLASS (0xADDRESS): " prefixes (a message passed on by another object has several),
 * at most `limit` characters. QuotedNames() lists names in a message. Not wrapped: an
 * internal helper of the modules.
 */
#ifndef vtkIllustrationMessages_h
#define vtkIllustrationMessages_h

#include <cctype>
#include <string>
#include <vector>

namespace vtkIllustration
{
inline std::string MessageText(const char* message, size_t limit = 200)
{
  std::string text = message ? message : "";
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.pop_back();
  }
  const size_t nl = text.find_last_of('\n');
  if (nl != std::string::npos)
  {
    text = text.substr(nl + 1);
  }
  // Drop leading "Name (0x1234abcd): " prefixes.
  for (;;)
  {
    const size_t open = text.find(" (0x");
    const size_t close = open == std::string::npos ? open : text.find("): ", open);
    bool name = open != std::string::npos && open > 0 && close != std::string::npos;
    for (size_t i = 0; name && i < open; ++i)
    {
      name = std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_';
    }
    for (size_t i = open + 4; name && i < close; ++i)
    {
      name = std::isxdigit(static_cast<unsigned char>(text[i])) != 0;
    }
    if (!name)
    {
      break;
    }
    text = text.substr(close + 3);
  }
  if (text.size() > limit)
  {
    text = text.substr(0, limit) + "...";
  }
  return text;
}

/// 'a', 'b', 'c': the first `most` names, quoted and each cut at 80 characters, then
/// ", ..." when there are more.
inline std::string QuotedNames(const std::vector<std::string>& names, size_t most = 5)
{
  std::string list;
  for (size_t i = 0; i < names.size() && i < most; ++i)
  {
    list += (i ? ", '" : "'") + names[i].substr(0, 80) + "'";
  }
  return names.size() > most ? list + ", ..." : list;
}
}

#endif
