#include "io/core/xml_events.hpp"

#include <expat.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "io/core/io_error.hpp"

namespace brink::io {

std::optional<std::string_view> XmlTag::attribute(std::string_view key) const {
  for (const char** a = attributes; a && a[0]; a += 2)
    if (key == a[0]) return std::string_view(a[1]);
  return std::nullopt;
}

namespace {

struct ParserDeleter {
  void operator()(XML_ParserStruct* parser) const { XML_ParserFree(parser); }
};

struct Session {
  XML_Parser parser;
  const std::function<XmlNext(const XmlTag&)>* on_start;
  const std::function<void(const XmlTag&)>* on_end;
  std::optional<XmlTag> stopped_at;
  std::exception_ptr error;  // a handler's exception, rethrown once expat has returned
  bool doctype = false;
};

XmlTag current_tag(Session& s, const char* name, const char** attributes) {
  XmlTag tag;
  tag.name = name;
  tag.attributes = attributes;
  tag.begin = static_cast<std::size_t>(XML_GetCurrentByteIndex(s.parser));
  tag.end = tag.begin + static_cast<std::size_t>(XML_GetCurrentByteCount(s.parser));
  tag.line = XML_GetCurrentLineNumber(s.parser);
  return tag;
}

void XMLCALL start_element(void* user, const XML_Char* name, const XML_Char** attributes) {
  auto& s = *static_cast<Session*>(user);
  try {
    const XmlTag tag = current_tag(s, name, attributes);
    if ((*s.on_start)(tag) == XmlNext::stop) {
      s.stopped_at = tag;
      s.stopped_at->attributes = nullptr;  // expat's strings do not outlive the handler
      XML_StopParser(s.parser, XML_FALSE);
    }
  } catch (...) {
    s.error = std::current_exception();
    XML_StopParser(s.parser, XML_FALSE);
  }
}

void XMLCALL end_element(void* user, const XML_Char* name) {
  auto& s = *static_cast<Session*>(user);
  try {
    (*s.on_end)(current_tag(s, name, nullptr));
  } catch (...) {
    s.error = std::current_exception();
    XML_StopParser(s.parser, XML_FALSE);
  }
}

void XMLCALL start_doctype(void* user, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  auto& s = *static_cast<Session*>(user);
  s.doctype = true;
  XML_StopParser(s.parser, XML_FALSE);
}

}  // namespace

std::optional<XmlTag> parse_xml(const std::filesystem::path& path, std::string_view bytes,
                                const std::function<XmlNext(const XmlTag&)>& on_start,
                                const std::function<void(const XmlTag&)>& on_end) {
  const std::unique_ptr<XML_ParserStruct, ParserDeleter> parser(XML_ParserCreate("UTF-8"));
  if (!parser) throw_internal(path, "cannot create an XML parser (out of memory)");
  Session session{parser.get(), &on_start, &on_end, std::nullopt, nullptr};
  XML_SetUserData(parser.get(), &session);
  XML_SetElementHandler(parser.get(), start_element, end_element);
  XML_SetStartDoctypeDeclHandler(parser.get(), start_doctype);

  // In pieces: expat takes an int length, and given a whole file at once it passes over all of it
  // even when a handler stops at <AppendedData> (a 52 MB raw .vtu took 0.9 s instead of none).
  constexpr std::size_t piece = std::size_t{1} << 20;
  std::size_t fed = 0;
  XML_Status status = XML_STATUS_OK;
  do {
    const std::size_t size = std::min(piece, bytes.size() - fed);
    const bool last = fed + size == bytes.size();
    status = XML_Parse(parser.get(), bytes.data() + fed, static_cast<int>(size), last);
    fed += size;
  } while (status == XML_STATUS_OK && fed < bytes.size() && !session.stopped_at);

  if (session.error) std::rethrow_exception(session.error);
  const unsigned long line = XML_GetCurrentLineNumber(parser.get());
  const unsigned long column = XML_GetCurrentColumnNumber(parser.get());
  const long long offset = XML_GetCurrentByteIndex(parser.get());
  if (session.doctype)
    throw_input(path, "line {}: a DOCTYPE declaration (not allowed in VTK XML files)", line);
  if (session.stopped_at) return session.stopped_at;
  if (status != XML_STATUS_OK)
    throw_input(path, "line {}, column {} (byte {}): XML error: {}", line, column + 1, offset,
                XML_ErrorString(XML_GetErrorCode(parser.get())));
  return std::nullopt;
}

}  // namespace brink::io
