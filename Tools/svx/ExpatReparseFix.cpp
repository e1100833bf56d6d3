// Works around VTK 9.2's XML reader on Debian 12: its expat (2.5.0+deb12u5) carries the
// "reparse deferral" fix of CVE-2023-52425, which keeps the end tags that vtkXMLDataParser
// feeds in artificially before appended data, so every .vti with appended data (ParaView's
// default) fails with "not well-formed (invalid token)" (VTK issue 19258, fixed in VTK 9.3.1).
// This library comes first in svx's link order, so VTK's call to XML_ParserCreate lands here:
// the parser is created as usual, with reparse deferral turned off as VTK >= 9.3.1 does.
#include <dlfcn.h>
#include <expat.h>

extern "C" XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  using Create = XML_Parser (*)(const XML_Char*);
  using SetDeferral = XML_Bool (*)(XML_Parser, XML_Bool);
  static const auto create = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "XML_ParserCreate"));
  // Older expat has no deferral and no such function: nothing to turn off.
  static const auto setDeferral = reinterpret_cast<SetDeferral>(dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled"));
  XML_Parser parser = create ? create(encoding) : nullptr;
  if (parser && setDeferral)
  {
    setDeferral(parser, XML_FALSE);
  }
  return parser;
}
