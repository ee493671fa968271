// The LMCP object layouts the binary codec knows: the CMASI series, version
// 3, IMPACT, version 14 (the MDMs that UxAS and AMASE's lmcplib.jar
// are generated from), three structs of UxAS's UXTASK 7 and spaplan's own
// TEMPORAL 1 (SoI's TemporalAutomationRequest). Each
// struct lists its own fields; on the wire a struct's inherited fields come
// first (the base's, then its own). docs/formats.md, "LMCP on the wire".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spaplan::interop::lmcp::schema {

enum class Kind { Bool, Byte, Char, Int16, UInt16, Int32, UInt32, Int64, Real32, Real64, String, Enum, Object };

struct EnumDef {
  std::string name;
  std::vector<std::pair<std::string, std::int32_t>> entries;
  const std::string* name_of(std::int32_t v) const;
  bool value_of(const std::string& name, std::int32_t& v) const;
};

struct TypeDef;

struct FieldDef {
  std::string name;
  Kind kind = Kind::Int64;
  bool array = false;        // unbounded array: a uint16 count, then the items
  std::string ref;           // enum or struct name for Enum / Object
  const EnumDef* en = nullptr;
  const TypeDef* object = nullptr;
  bool null_default = false;  // an Object field that is null unless given
  std::string default_text;   // the MDM default ("" for 0, empty, false)
};

struct TypeDef {
  std::string series;
  std::uint64_t series_id = 0;
  std::uint16_t version = 0;
  std::uint32_t type = 0;
  std::string name;
  const TypeDef* parent = nullptr;
  std::vector<FieldDef> own;
  std::vector<const FieldDef*> fields;  // wire order: inherited first
  bool is_a(const TypeDef* base) const;
  std::string full_name() const;  // "afrl.cmasi.AirVehicleState"
};

const TypeDef* find(std::uint64_t series_id, std::uint32_t type);
const TypeDef* find(const std::string& series, const std::string& name);
std::vector<std::string> names(const std::string& series);
// "CMASI" as LMCP writes a series name: eight ASCII bytes, big-endian.
std::uint64_t series_id(const std::string& name);
std::string series_name(std::uint64_t id);  // printable, for messages

}  // namespace spaplan::interop::lmcp::schema
