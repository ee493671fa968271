// LMCP on the wire: the binary form of LMCP objects and the sentinel
// framing UxAS and AMASE put around them on TCP (docs/formats.md, "LMCP on
// the wire").
//
// An LMCP message is "LMCP", a uint32 size, the object and a uint32
// checksum (all big-endian). The object is a bool (not null), the int64
// series name, the uint32 type, the uint16 series version and the fields
// in MDM order, inherited ones first. Arrays carry a uint16 count, strings a
// uint16 length, nested objects the same not-null flag and header.
//
// This codec is schema-driven (the CMASI 3 and IMPACT 14 structs, UXTASK's
// UniqueAutomationRequest/Response and PlanningState, and SoI's
// TemporalAutomationRequest in a TEMPORAL series of spaplan's own) and converts between
// the binary form and LMCP XML, the form the UxAS import reads and the
// AutomationResponse writer produces, so both paths share one reader.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace spaplan::interop::lmcp {

// A decoded object: its series, type name and the object as LMCP XML
// (<Name Series="CMASI">...</Name>, every field, inherited ones included).
struct Decoded {
  std::string series;    // "CMASI"; for an unknown object, the wire's series name
  std::string type;      // "AirVehicleState"; "" when the type is unknown
  std::uint32_t type_id = 0;
  std::string full_name;  // "afrl.cmasi.AirVehicleState" ("" when unknown)
  std::string xml;       // "" when the type is unknown or the object is null
};

// Bad bytes. what() says where ("byte 41 (AirVehicleState/Location/Latitude)")
// and what was expected.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One LMCP message (header, object, checksum) -> object. A message whose
// top-level type is not in the schema is returned with an empty `type`
// (the caller skips it: its size is in the header). Throws WireError.
// A checksum of 0 means "not computed" (as lmcplib writes it when asked
// not to) and is accepted.
Decoded unpack(std::string_view message);

// LMCP XML of one object -> LMCP message with its checksum. Missing fields
// take their MDM defaults. Throws mission::InputError naming `source` and
// the element path.
std::string pack(const std::string& xml, const std::string& source = "LMCP XML");
// The full type name ("afrl.cmasi.AutomationResponse") of an XML object.
std::string full_name_of(const std::string& xml, const std::string& source = "LMCP XML");

// The object types the codec knows in a series ("CMASI", "IMPACT", "UXTASK", "TEMPORAL"), by
// name ("AirVehicleState"), in type id order.
std::vector<std::string> known_types(const std::string& series = "CMASI");

// ------------------------------------------------------------ framing

// UxAS's AddressedAttributedMessage: "address$contentType|descriptor|
// sourceGroup|sourceEntityId|sourceServiceId$payload".
struct Frame {
  std::string address;       // the full type name for broadcast LMCP
  std::string content_type;  // "lmcp"
  std::string descriptor;    // the full type name
  std::string source_group;
  std::string source_entity = "0";
  std::string source_service = "0";
  std::string payload;       // an LMCP message
  std::size_t offset = 0;    // stream byte where its sentinel started (for messages)
};

// The frame for an LMCP message, as lmcplib's packMessage writes it:
// address and descriptor the full type name, content type "lmcp".
Frame lmcp_frame(std::string payload, const std::string& full_name);

// The sentinel string around a frame: "+=+=+=+=" SIZE "#@#@#@#@" DATA
// "!%!%!%!%" CHECKSUM "?^?^?^?^", DATA the addressed message, SIZE its byte
// count and CHECKSUM the sum of its bytes (uint32), both in decimal.
std::string sentinel(const Frame& f);

// Reads frames out of a byte stream fed in arbitrary pieces. A bad frame
// (size or checksum wrong, a marker missing, a malformed address or
// attribute part) is reported with its stream offset and skipped; reading
// resumes at the next sentinel. Bytes outside frames are skipped too.
class FrameReader {
 public:
  explicit FrameReader(std::size_t max_frame = 16u << 20) : max_(max_frame) {}
  void feed(std::string_view bytes);
  // The next complete frame, if any; an error is returned (and the bad
  // bytes dropped) through `error` with no frame.
  std::optional<Frame> next(std::string* error);
  // Forget a partial frame (after a disconnect); offsets keep counting.
  void reset();
  std::size_t buffered() const { return buf_.size(); }

 private:
  std::string buf_;
  std::size_t base_ = 0;  // stream offset of buf_[0]
  // Bytes outside frames since the last frame, reported once (none after a
  // bad frame, whose error covers them).
  std::size_t noise_at_ = 0, noise_ = 0;
  bool after_bad_ = false;
  std::size_t max_;
};

}  // namespace spaplan::interop::lmcp
