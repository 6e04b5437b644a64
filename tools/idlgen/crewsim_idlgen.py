#!/usr/bin/env python3
"""crewsim IDL generator: vendor-neutral C++ structs and per-vendor conversions.

idl/ is the one definition of every message. fastddsgen and idlc generate the
vendor types from it; this script parses the same files (the small IDL subset
crewsim uses) and writes, into --out:

  neutral/crewsim/msg/<file>.h      plain C++ structs (namespace crewsim::msg), no vendor type
  neutral/crewsim/msg/types.h       TypeId, TypeInfo, TopicTraits<T>, type-erased sample ops
  neutral/types.cc                  TypeInfo table, printers, type-erased ops
  fastdds/crewsim_fastdds/convert.h  neutral <-> fastddsgen classes (namespace crewsim::msg::fastdds)
  fastdds/convert.cc
  cyclonedds/crewsim_cyclonedds/convert.h  neutral <-> idlc C structs (namespace crewsim::msg::cyclonedds)
  cyclonedds/convert.cc

Supported IDL: modules, `const`, `@final` structs (`@appendable`/`@mutable` are rejected:
they cannot interoperate between Fast DDS 2.9 and Cyclone 0.10), `@key`,
primitive types, string<N>, fixed arrays [N] (one dimension), sequence<Struct, N>,
nested structs. A topic type is a struct whose first member is `SampleHeader header`.
Anything else is rejected with the file and line, so the subset cannot drift silently.
"""
import argparse
import os
import re
import sys

PRIMS = {
    "boolean": ("bool", "bool"),
    "octet": ("uint8_t", "uint8_t"),
    "char": ("char", "char"),
    "short": ("int16_t", "int16_t"),
    "unsigned short": ("uint16_t", "uint16_t"),
    "long": ("int32_t", "int32_t"),
    "unsigned long": ("uint32_t", "uint32_t"),
    "long long": ("int64_t", "int64_t"),
    "unsigned long long": ("uint64_t", "uint64_t"),
    "float": ("float", "float"),
    "double": ("double", "double"),
}


class Field:
    def __init__(self, name, kind, base, bound, dim, key, comment):
        self.name, self.kind, self.base, self.bound = name, kind, base, bound
        self.dim, self.key, self.comment = dim, key, comment
        # kind: prim | string | struct | seq (of struct)


class Struct:
    def __init__(self, name, ext, module, src):
        self.name, self.ext, self.module, self.src = name, ext, module, src
        self.fields = []

    @property
    def is_topic(self):
        return bool(self.fields) and self.fields[0].name == "header" and \
            self.fields[0].base == "SampleHeader"


class Const:
    def __init__(self, name, ctype, value, comment):
        self.name, self.ctype, self.value, self.comment = name, ctype, value, comment


def fail(path, lineno, msg):
    sys.exit(f"{path}:{lineno}: crewsim_idlgen: {msg}")


def parse(path):
    """Returns (module path list, items) where items are Struct/Const in order."""
    items = []
    modules = []
    pending_ext = None
    cur = None
    consts = {}
    with open(path) as f:
        lines = f.readlines()
    for n, raw in enumerate(lines, 1):
        comment = ""
        line = raw
        if "//" in line:
            line, comment = line.split("//", 1)
            comment = comment.strip()
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        m = re.fullmatch(r"module\s+(\w+)\s*\{", line)
        if m:
            modules.append(m.group(1))
            continue
        if line == "};":
            if cur is not None:
                items.append(cur)
                cur = None
            elif modules:
                modules.pop()
            else:
                fail(path, n, "unbalanced '};'")
            continue
        m = re.fullmatch(r"@(final|appendable|mutable)", line)
        if m:
            if m.group(1) != "final":
                # Measured: Fast DDS 2.9 (fastcdr 1.x) writes only XCDR1, and Cyclone 0.10
                # refuses XCDR1 for a non-final type (dds_create_topic fails), so an
                # @appendable or @mutable type could never cross vendors.
                fail(path, n, f"@{m.group(1)} cannot interoperate: Fast DDS 2.9 speaks only XCDR1 "
                     "and Cyclone DDS 0.10 rejects XCDR1 for non-final types; use @final")
            pending_ext = m.group(1)
            continue
        m = re.fullmatch(r"struct\s+(\w+)\s*\{", line)
        if m:
            if pending_ext is None:
                fail(path, n, f"struct {m.group(1)} needs an explicit @final")
            cur = Struct(m.group(1), pending_ext, list(modules), os.path.basename(path))
            pending_ext = None
            continue
        m = re.fullmatch(r"const\s+(.+?)\s+(\w+)\s*=\s*(\w+)\s*;", line)
        if m and cur is None:
            t = m.group(1)
            if t not in PRIMS:
                fail(path, n, f"const type '{t}' not supported")
            c = Const(m.group(2), PRIMS[t][0], m.group(3), comment)
            consts[c.name] = c
            items.append(c)
            continue
        if cur is not None:
            m = re.fullmatch(r"(@key\s+)?(.+?)\s+(\w+)\s*(\[\s*(\w+)\s*\])?\s*;", line)
            if not m:
                fail(path, n, f"cannot parse member '{line}'")
            key = bool(m.group(1))
            t = m.group(2).strip()
            name = m.group(3)
            dim = m.group(5)
            bound = None
            ms = re.fullmatch(r"string\s*<\s*(\w+)\s*>", t)
            mq = re.fullmatch(r"sequence\s*<\s*(\w+)\s*,\s*(\w+)\s*>", t)
            if t in PRIMS:
                kind, base = "prim", t
            elif ms:
                kind, base, bound = "string", "string", ms.group(1)
            elif mq:
                kind, base, bound = "seq", mq.group(1), mq.group(2)
                if base in PRIMS:
                    fail(path, n, "sequence of a primitive type is not supported; use an array")
            elif t == "string":
                fail(path, n, "unbounded string not supported: use string<N>")
            elif re.fullmatch(r"\w+", t):
                kind, base = "struct", t
            else:
                fail(path, n, f"type '{t}' not supported")
            if dim and kind == "seq":
                fail(path, n, "arrays of sequences are not supported")
            cur.fields.append(Field(name, kind, base, bound, dim, key, comment))
            continue
        fail(path, n, f"cannot parse '{line}'")
    if cur is not None or modules:
        fail(path, len(lines), "unterminated struct or module")
    return items


def snake(name):
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def neutral_type(f):
    if f.kind == "prim":
        t = PRIMS[f.base][0]
    elif f.kind == "string":
        t = "std::string"
    elif f.kind == "struct":
        t = f.base
    else:
        t = f"std::vector<{f.base}>"
    if f.dim:
        t = f"std::array<{t}, {f.dim}>"
    return t


def gen_neutral_header(fname, items, includes):
    guard = "CREWSIM_MSG_" + fname.upper().replace(".", "_")
    o = [f"// Generated by tools/idlgen/crewsim_idlgen.py from idl/{fname}. Do not edit.",
         "#pragma once", "", "#include <array>", "#include <cstdint>", "#include <ostream>",
         "#include <string>", "#include <vector>", ""]
    for inc in includes:
        o.append(f'#include "crewsim/msg/{inc[:-4]}.h"')
    o += ["", "namespace crewsim::msg {", ""]
    for it in items:
        if isinstance(it, Const):
            o.append(f"inline constexpr {it.ctype} {it.name} = {it.value};"
                     + (f"  ///< {it.comment}" if it.comment else ""))
            continue
        o.append("")
        o.append(f"/// IDL `@{it.ext} struct {'::'.join(it.module)}::{it.name}` ({fname}).")
        o.append(f"struct {it.name} {{")
        for f in it.fields:
            note = ("[key] " if f.key else "") + f.comment
            if f.kind == "string":
                note += f" (at most {f.bound} characters)"
            if f.kind == "seq":
                note += f" (at most {f.bound} elements)"
            o.append(f"  {neutral_type(f)} {f.name}{{}};  ///< {note}")
        o.append(f"  bool operator==(const {it.name}& other) const;")
        o.append(f"  bool operator!=(const {it.name}& other) const {{ return !(*this == other); }}")
        o.append("};")
        o.append(f"/// Prints every field, one per line, indented by `indent` spaces.")
        o.append(f"void Print(std::ostream& os, const {it.name}& v, int indent = 0);")
    o += ["", "}  // namespace crewsim::msg", ""]
    return "\n".join(o)


def gen_neutral_impl(structs):
    o = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         '#include "crewsim/msg/types.h"', "", "#include <charconv>", "#include <cmath>", "#include <string>", "",
         "namespace crewsim::msg {", "namespace {",
         "void Indent(std::ostream& os, int n) { for (int i = 0; i < n; ++i) os << ' '; }",
         "template <class T> void PrintValue(std::ostream& os, const T& v, int) { os << v; }",
         "inline void PrintValue(std::ostream& os, const uint8_t& v, int) { os << static_cast<unsigned>(v); }",
         "inline void PrintValue(std::ostream& os, const bool& v, int) { os << (v ? \"true\" : \"false\"); }",
         "inline void PrintValue(std::ostream& os, const std::string& v, int) { os << '\"' << v << '\"'; }",
         "// Treats two NaNs as equal so a round trip of NaN fields compares equal.",
         "inline bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }",
         "inline bool Same(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }",
         "template <class T> bool Same(const T& a, const T& b) { return a == b; }",
         "template <class T, size_t N> bool Same(const std::array<T, N>& a, const std::array<T, N>& b) {",
         "  for (size_t i = 0; i < N; ++i) if (!Same(a[i], b[i])) return false;",
         "  return true;", "}",
         "template <class T> bool Same(const std::vector<T>& a, const std::vector<T>& b) {",
         "  if (a.size() != b.size()) return false;",
         "  for (size_t i = 0; i < a.size(); ++i) if (!Same(a[i], b[i])) return false;",
         "  return true;", "}",
         "}  // namespace", ""]
    names = {s.name for s in structs}
    for s in structs:
        o.append(f"bool {s.name}::operator==(const {s.name}& other) const {{")
        o.append("  return " + " &&\n         ".join(
            f"Same({f.name}, other.{f.name})" for f in s.fields) + ";")
        o.append("}")
    for s in structs:
        o.append(f"void Print(std::ostream& os, const {s.name}& v, int indent);")
    o.append("namespace {")
    for s in structs:
        o.append(f"inline void PrintValue(std::ostream& os, const {s.name}& v, int indent) "
                 "{ os << '\\n'; Print(os, v, indent + 2); }")
    o.append("}  // namespace")
    for s in structs:
        o.append(f"void Print(std::ostream& os, const {s.name}& v, int indent) {{")
        for f in s.fields:
            o.append(f'  Indent(os, indent); os << "{f.name}:";')
            if f.dim or f.kind == "seq":
                nested = f.kind in ("struct", "seq")
                if nested:
                    o.append("  os << '\\n';")
                o.append(f"  for (size_t i = 0; i < v.{f.name}.size(); ++i) {{")
                if nested:
                    o.append(f"    Indent(os, indent + 2); os << \"[\" << i << \"]\";")
                    o.append(f"    PrintValue(os, v.{f.name}[i], indent + 2);")
                else:
                    o.append(f"    os << (i == 0 ? \" [\" : \", \"); PrintValue(os, v.{f.name}[i], indent);")
                o.append("  }")
                if not nested:
                    o.append(f"  os << ']';")
                    o.append("  os << '\\n';")
            elif f.kind == "struct":
                o.append(f"  PrintValue(os, v.{f.name}, indent);")
            else:
                o.append(f"  os << ' '; PrintValue(os, v.{f.name}, indent); os << '\\n';")
        o.append("}")
    topics = [s for s in structs if s.is_topic]
    o.append("")
    o += gen_csv(structs)
    o.append("namespace {")
    o.append("template <class T> void* NewT() { return new T(); }")
    o.append("template <class T> void DeleteT(void* p) { delete static_cast<T*>(p); }")
    o.append("template <class T> void CopyT(const void* from, void* to) "
             "{ *static_cast<T*>(to) = *static_cast<const T*>(from); }")
    o.append("template <class T> void PrintT(std::ostream& os, const void* p) "
             "{ Print(os, *static_cast<const T*>(p), 2); }")
    o.append("template <class T> SampleHeader* HeaderT(void* p) "
             "{ return &static_cast<T*>(p)->header; }")
    o.append("template <class T> void CsvHeaderT(std::string& out) "
             "{ CsvHeader(out, \"\", static_cast<const T*>(nullptr)); }")
    o.append("template <class T> void CsvRowT(std::string& out, const void* p) "
             "{ CsvRow(out, *static_cast<const T*>(p)); }")
    o.append("const TypeInfo kTypes[] = {")
    for s in topics:
        keys = ", ".join(f.name for f in s.fields if f.key)
        o.append(f'  {{TypeId::k{s.name}, "{s.name}", "{"::".join(s.module)}::{s.name}", '
                 f'"{snake(s.name)}", "{keys}", "{s.ext}", &NewT<{s.name}>, &DeleteT<{s.name}>, '
                 f'&CopyT<{s.name}>, &PrintT<{s.name}>, &HeaderT<{s.name}>, '
                 f'&CsvHeaderT<{s.name}>, &CsvRowT<{s.name}>}},')
    o.append("};")
    o.append("}  // namespace")
    o.append("")
    o.append("const std::vector<TypeId>& AllTypeIds() {")
    o.append("  static const std::vector<TypeId> ids = {"
             + ", ".join(f"TypeId::k{s.name}" for s in topics) + "};")
    o.append("  return ids;")
    o.append("}")
    o.append("const TypeInfo& GetTypeInfo(TypeId id) { return kTypes[static_cast<int>(id)]; }")
    o.append("}  // namespace crewsim::msg")
    o.append("")
    return "\n".join(o)


def csv_columns(s, by_name):
    """Number of CSV columns a struct flattens to (csv: see gen_csv)."""
    n = 0
    for f in s.fields:
        reps = f.dim or 1
        if f.kind == "struct":
            n += reps * csv_columns(by_name[f.base], by_name)
        elif f.kind == "seq":
            n += 1 + f.bound * csv_columns(by_name[f.base], by_name)
        else:
            n += reps
    return n


def gen_csv(structs):
    """CSV flattening of every struct: CsvHeader appends ",name" per column (nested
    members as "outer.inner", array elements as "name.0", "name.1", ...; a
    sequence<S, N> as "name.size" and N slots of S, empty past the size), CsvRow the
    values in the same order (numbers in their shortest round-trip form, booleans 0/1,
    strings quoted as RFC 4180 wants)."""
    by_name = {s.name: s for s in structs}
    o = ["namespace {",
         "void CsvName(std::string& out, const std::string& prefix, const char* name) {",
         "  out += ','; out += prefix; out += name;", "}",
         "template <class T> void CsvValue(std::string& out, const T& v) {",
         "  char buf[32];",
         "  const auto r = std::to_chars(buf, buf + sizeof buf, v);",
         "  out += ','; out.append(buf, r.ptr);", "}",
         "void CsvValue(std::string& out, const bool& v) { out += v ? \",1\" : \",0\"; }",
         "void CsvValue(std::string& out, const uint8_t& v) { CsvValue(out, static_cast<unsigned>(v)); }",
         "void CsvValue(std::string& out, const char& v) { CsvValue(out, static_cast<int>(v)); }",
         "void CsvValue(std::string& out, const std::string& v) {",
         "  out += \",\\\"\";",
         "  for (char c : v) { if (c == '\"') out += '\"'; out += c; }",
         "  out += '\"';", "}",
         "void CsvBlank(std::string& out, int columns) { out.append(static_cast<size_t>(columns), ','); }"]
    for s in structs:
        o.append(f"void CsvHeader(std::string& out, const std::string& prefix, const {s.name}*);")
        o.append(f"void CsvRow(std::string& out, const {s.name}& v);")
    for s in structs:
        o.append(f"void CsvHeader(std::string& out, const std::string& prefix, const {s.name}*) {{")
        for f in s.fields:
            if f.kind == "struct":
                null = f"static_cast<const {f.base}*>(nullptr)"
                if f.dim:
                    o.append(f"  for (size_t i = 0; i < {f.dim}; ++i) "
                             f"CsvHeader(out, prefix + \"{f.name}.\" + std::to_string(i) + \".\", {null});")
                else:
                    o.append(f"  CsvHeader(out, prefix + \"{f.name}.\", {null});")
            elif f.kind == "seq":
                null = f"static_cast<const {f.base}*>(nullptr)"
                o.append(f"  CsvName(out, prefix, \"{f.name}.size\");")
                o.append(f"  for (size_t i = 0; i < {f.bound}; ++i) "
                         f"CsvHeader(out, prefix + \"{f.name}.\" + std::to_string(i) + \".\", {null});")
            elif f.dim:
                o.append(f"  for (size_t i = 0; i < {f.dim}; ++i) "
                         f"CsvName(out, prefix, (\"{f.name}.\" + std::to_string(i)).c_str());")
            else:
                o.append(f"  CsvName(out, prefix, \"{f.name}\");")
        o.append("}")
        o.append(f"void CsvRow(std::string& out, const {s.name}& v) {{")
        for f in s.fields:
            fn = "CsvRow(out, " if f.kind == "struct" else "CsvValue(out, "
            if f.kind == "seq":
                cols = csv_columns(by_name[f.base], by_name)
                o.append(f"  CsvValue(out, static_cast<unsigned>(v.{f.name}.size()));")
                o.append(f"  for (size_t i = 0; i < {f.bound}; ++i) {{")
                o.append(f"    if (i < v.{f.name}.size()) CsvRow(out, v.{f.name}[i]);")
                o.append(f"    else CsvBlank(out, {cols});")
                o.append("  }")
            elif f.dim:
                o.append(f"  for (const auto& e : v.{f.name}) {fn}e);")
            else:
                o.append(f"  {fn}v.{f.name});")
        o.append("}")
    o.append("}  // namespace")
    return o


def gen_types_header(files, structs):
    topics = [s for s in structs if s.is_topic]
    o = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         "// The registry of topic types: every IDL struct whose first member is",
         "// `SampleHeader header`, with its DDS type name and default topic name.",
         "#pragma once", "", "#include <cstddef>", "#include <ostream>", "#include <string>", "#include <vector>", ""]
    for f in files:
        o.append(f'#include "crewsim/msg/{f[:-4]}.h"')
    o += ["", "namespace crewsim::msg {", "",
          "/// One value per topic type, in the order of the IDL files.",
          "enum class TypeId : int {"]
    for s in topics:
        o.append(f"  k{s.name},")
    o += ["};", "",
          "/// Static facts about a topic type plus type-erased operations on a neutral sample.",
          "struct TypeInfo {",
          "  TypeId id;",
          "  const char* name;           ///< neutral C++ name, e.g. \"RowerSample\"",
          "  const char* dds_type_name;  ///< registered DDS type name, e.g. \"crewsim::RowerSample\"",
          "  const char* default_topic;  ///< topic name and key in deploy/qos/topics.yaml",
          "  const char* keys;           ///< comma-separated @key members",
          "  const char* extensibility;  ///< \"final\" or \"appendable\"",
          "  void* (*new_sample)();",
          "  void (*delete_sample)(void*);",
          "  void (*copy_sample)(const void* from, void* to);",
          "  void (*print_sample)(std::ostream& os, const void* sample);",
          "  SampleHeader* (*header)(void* sample);",
          "  /// Appends \",name\" for every CSV column of the type: nested members as",
          "  /// \"outer.inner\", array elements \"name.0\", \"name.1\", a bounded sequence as",
          "  /// \"name.size\" and then its bound's slots (empty past the size).",
          "  void (*csv_header)(std::string& out);",
          "  /// Appends \",value\" per column, in csv_header's order: numbers in their",
          "  /// shortest round-trip form, booleans 0/1, strings quoted (RFC 4180).",
          "  void (*csv_row)(std::string& out, const void* sample);",
          "};", "",
          "const std::vector<TypeId>& AllTypeIds();",
          "const TypeInfo& GetTypeInfo(TypeId id);", "",
          "/// TopicTraits<T>::kId maps a neutral struct to its TypeId.",
          "template <class T> struct TopicTraits;"]
    for s in topics:
        o.append(f"template <> struct TopicTraits<{s.name}> {{ static constexpr TypeId kId = TypeId::k{s.name}; }};")
    o += ["", "}  // namespace crewsim::msg", ""]
    return "\n".join(o)


# ---------------------------------------------------------------- Fast DDS

def fast_elem_to(f, src, dst):
    if f.kind == "prim":
        return f"{dst} = {src};"
    if f.kind == "string":
        return (f'CheckString({src}, {f.bound}, "{f.name}"); {dst} = {src}.c_str();')
    return f"ToVendor({src}, {dst});"


def fast_elem_from(f, src, dst):
    if f.kind == "prim":
        return f"{dst} = {src};"
    if f.kind == "string":
        return f"{dst} = {src}.to_string();"
    return f"FromVendor({src}, {dst});"


def gen_fast(files, structs, out_dir):
    h = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         "// Conversions between the neutral structs (crewsim::msg) and fastddsgen's",
         "// classes (crewsim::*), plus type-erased operations per TypeId.",
         "#pragma once", "", '#include "crewsim/msg/types.h"', "",
         "#include <fastdds/dds/topic/TopicDataType.hpp>", ""]
    for f in files:
        h.append(f'#include "crewsim_fastdds/{f[:-4]}PubSubTypes.h"')
    h += ["", "namespace crewsim::msg::fastdds {", ""]
    for s in structs:
        fq = "::" + "::".join(s.module) + "::" + s.name
        h.append(f"void ToVendor(const {s.name}& in, {fq}& out);")
        h.append(f"void FromVendor(const {fq}& in, {s.name}& out);")
    h += ["",
          "/// Type-erased operations for one topic type.",
          "struct TypeOps {",
          "  TypeId id;",
          "  eprosima::fastdds::dds::TopicDataType* (*new_type_support)();",
          "  void* (*new_vendor_sample)();",
          "  void (*delete_vendor_sample)(void*);",
          "  void (*to_vendor)(const void* neutral, void* vendor);",
          "  void (*from_vendor)(const void* vendor, void* neutral);",
          "};",
          "const TypeOps& GetTypeOps(TypeId id);",
          "", "}  // namespace crewsim::msg::fastdds", ""]
    c = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         '#include "crewsim_fastdds/convert.h"', "",
         '#include "crewsim/util/check.h"', "",
         "namespace crewsim::msg::fastdds {", "namespace {",
         "void CheckString(const std::string& s, size_t bound, const char* field) {",
         "  CREWSIM_THROW_UNLESS(s.size() <= bound, \"string field \", field, \" holds \", s.size(),",
         "                       \" characters, the IDL bound is \", bound);",
         "}", "}  // namespace", ""]
    for s in structs:
        fq = "::" + "::".join(s.module) + "::" + s.name
        c.append(f"void ToVendor(const {s.name}& in, {fq}& out) {{")
        for f in s.fields:
            if f.kind == "seq":
                c.append(f"  CREWSIM_THROW_UNLESS(in.{f.name}.size() <= {f.bound}, \"{s.name}.{f.name} holds \", "
                         f"in.{f.name}.size(), \" elements, the IDL bound is {f.bound}\");")
                c.append(f"  out.{f.name}().resize(in.{f.name}.size());")
                c.append(f"  for (size_t i = 0; i < in.{f.name}.size(); ++i) ToVendor(in.{f.name}[i], out.{f.name}()[i]);")
            elif f.dim:
                c.append(f"  for (size_t i = 0; i < in.{f.name}.size(); ++i) {{ "
                         + fast_elem_to(f, f"in.{f.name}[i]", f"out.{f.name}()[i]") + " }")
            else:
                c.append("  " + fast_elem_to(f, f"in.{f.name}", f"out.{f.name}()"))
        c.append("}")
        c.append(f"void FromVendor(const {fq}& in, {s.name}& out) {{")
        for f in s.fields:
            if f.kind == "seq":
                c.append(f"  out.{f.name}.resize(in.{f.name}().size());")
                c.append(f"  for (size_t i = 0; i < out.{f.name}.size(); ++i) FromVendor(in.{f.name}()[i], out.{f.name}[i]);")
            elif f.dim:
                c.append(f"  for (size_t i = 0; i < out.{f.name}.size(); ++i) {{ "
                         + fast_elem_from(f, f"in.{f.name}()[i]", f"out.{f.name}[i]") + " }")
            else:
                c.append("  " + fast_elem_from(f, f"in.{f.name}()", f"out.{f.name}"))
        c.append("}")
    topics = [s for s in structs if s.is_topic]
    c.append("namespace {")
    c.append("template <class N, class V, class TS> eprosima::fastdds::dds::TopicDataType* NewTs() { return new TS(); }")
    c.append("template <class V> void* NewV() { return new V(); }")
    c.append("template <class V> void DeleteV(void* p) { delete static_cast<V*>(p); }")
    c.append("template <class N, class V> void ToV(const void* n, void* v) "
             "{ ToVendor(*static_cast<const N*>(n), *static_cast<V*>(v)); }")
    c.append("template <class N, class V> void FromV(const void* v, void* n) "
             "{ FromVendor(*static_cast<const V*>(v), *static_cast<N*>(n)); }")
    c.append("const TypeOps kOps[] = {")
    for s in topics:
        fq = "::" + "::".join(s.module) + "::" + s.name
        c.append(f"  {{TypeId::k{s.name}, &NewTs<{s.name}, {fq}, {fq}PubSubType>, &NewV<{fq}>, "
                 f"&DeleteV<{fq}>, &ToV<{s.name}, {fq}>, &FromV<{s.name}, {fq}>}},")
    c.append("};")
    c.append("}  // namespace")
    c.append("const TypeOps& GetTypeOps(TypeId id) { return kOps[static_cast<int>(id)]; }")
    c += ["}  // namespace crewsim::msg::fastdds", ""]
    write(os.path.join(out_dir, "fastdds", "crewsim_fastdds", "convert.h"), "\n".join(h))
    write(os.path.join(out_dir, "fastdds", "convert.cc"), "\n".join(c))


# ---------------------------------------------------------------- Cyclone DDS

def cyc_name(s_or_base, module):
    return "_".join(module + [s_or_base])


def gen_cyclone(files, structs, out_dir):
    by_name = {s.name: s for s in structs}
    h = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         "// Conversions between the neutral structs (crewsim::msg) and idlc's C structs",
         "// (crewsim_*), plus type-erased operations per TypeId.",
         "// ToVendor may allocate sequence buffers with dds_alloc; call",
         "// TypeOps::release_vendor (dds_sample_free DDS_FREE_CONTENTS, then zero) after use.",
         "#pragma once", "", '#include "crewsim/msg/types.h"', "",
         "#include <dds/dds.h>", ""]
    for f in files:
        h.append(f'#include "crewsim_cyclonedds/{f[:-4]}.h"')
    h += ["", "namespace crewsim::msg::cyclonedds {", ""]
    for s in structs:
        cn = cyc_name(s.name, s.module)
        h.append(f"void ToVendor(const {s.name}& in, {cn}& out);")
        h.append(f"void FromVendor(const {cn}& in, {s.name}& out);")
    h += ["",
          "/// Type-erased operations for one topic type.",
          "struct TypeOps {",
          "  TypeId id;",
          "  const dds_topic_descriptor_t* descriptor;",
          "  size_t vendor_size;  ///< sizeof the C struct (allocate zeroed)",
          "  void (*to_vendor)(const void* neutral, void* vendor);",
          "  void (*from_vendor)(const void* vendor, void* neutral);",
          "  void (*release_vendor)(void* vendor);  ///< frees what to_vendor allocated, zeroes the struct",
          "};",
          "const TypeOps& GetTypeOps(TypeId id);",
          "", "}  // namespace crewsim::msg::cyclonedds", ""]
    c = ["// Generated by tools/idlgen/crewsim_idlgen.py. Do not edit.",
         '#include "crewsim_cyclonedds/convert.h"', "", "#include <cstring>", "",
         '#include "crewsim/util/check.h"', "",
         "namespace crewsim::msg::cyclonedds {", "namespace {",
         "template <size_t M> void CopyString(const std::string& s, char (&out)[M], const char* field) {",
         "  CREWSIM_THROW_UNLESS(s.size() < M, \"string field \", field, \" holds \", s.size(),",
         "                       \" characters, the IDL bound is \", M - 1);",
         "  std::memcpy(out, s.c_str(), s.size() + 1);",
         "}",
         "template <size_t M> std::string ReadString(const char (&in)[M]) {",
         "  return std::string(in, strnlen(in, M));",
         "}",
         "}  // namespace", ""]

    def elem_to(f, src, dst):
        if f.kind == "prim":
            return f"{dst} = {src};"
        if f.kind == "string":
            return f'CopyString({src}, {dst}, "{f.name}");'
        return f"ToVendor({src}, {dst});"

    def elem_from(f, src, dst):
        if f.kind == "prim":
            return f"{dst} = {src};"
        if f.kind == "string":
            return f"{dst} = ReadString({src});"
        return f"FromVendor({src}, {dst});"

    for s in structs:
        cn = cyc_name(s.name, s.module)
        c.append(f"void ToVendor(const {s.name}& in, {cn}& out) {{")
        for f in s.fields:
            if f.kind == "seq":
                en = cyc_name(f.base, by_name[f.base].module)
                c.append(f"  CREWSIM_THROW_UNLESS(in.{f.name}.size() <= {f.bound}, \"{s.name}.{f.name} holds \", "
                         f"in.{f.name}.size(), \" elements, the IDL bound is {f.bound}\");")
                c.append(f"  out.{f.name}._length = static_cast<uint32_t>(in.{f.name}.size());")
                c.append(f"  out.{f.name}._maximum = out.{f.name}._length;")
                c.append(f"  out.{f.name}._release = true;")
                c.append(f"  out.{f.name}._buffer = out.{f.name}._length == 0 ? nullptr : static_cast<{en}*>("
                         f"dds_alloc(out.{f.name}._length * sizeof({en})));")
                c.append(f"  for (size_t i = 0; i < in.{f.name}.size(); ++i) ToVendor(in.{f.name}[i], out.{f.name}._buffer[i]);")
            elif f.dim:
                c.append(f"  for (size_t i = 0; i < in.{f.name}.size(); ++i) {{ "
                         + elem_to(f, f"in.{f.name}[i]", f"out.{f.name}[i]") + " }")
            else:
                c.append("  " + elem_to(f, f"in.{f.name}", f"out.{f.name}"))
        c.append("}")
        c.append(f"void FromVendor(const {cn}& in, {s.name}& out) {{")
        for f in s.fields:
            if f.kind == "seq":
                c.append(f"  out.{f.name}.resize(in.{f.name}._length);")
                c.append(f"  for (size_t i = 0; i < out.{f.name}.size(); ++i) FromVendor(in.{f.name}._buffer[i], out.{f.name}[i]);")
            elif f.dim:
                c.append(f"  for (size_t i = 0; i < out.{f.name}.size(); ++i) {{ "
                         + elem_from(f, f"in.{f.name}[i]", f"out.{f.name}[i]") + " }")
            else:
                c.append("  " + elem_from(f, f"in.{f.name}", f"out.{f.name}"))
        c.append("}")
    topics = [s for s in structs if s.is_topic]
    c.append("namespace {")
    c.append("template <class N, class V> void ToV(const void* n, void* v) "
             "{ ToVendor(*static_cast<const N*>(n), *static_cast<V*>(v)); }")
    c.append("template <class N, class V> void FromV(const void* v, void* n) "
             "{ FromVendor(*static_cast<const V*>(v), *static_cast<N*>(n)); }")
    c.append("template <class V> void ReleaseV(void* v, const dds_topic_descriptor_t* d) {")
    c.append("  dds_sample_free(v, d, DDS_FREE_CONTENTS);")
    c.append("  std::memset(v, 0, sizeof(V));")
    c.append("}")
    for s in topics:
        cn = cyc_name(s.name, s.module)
        c.append(f"void Release{s.name}(void* v) {{ ReleaseV<{cn}>(v, &{cn}_desc); }}")
    c.append("const TypeOps kOps[] = {")
    for s in topics:
        cn = cyc_name(s.name, s.module)
        c.append(f"  {{TypeId::k{s.name}, &{cn}_desc, sizeof({cn}), &ToV<{s.name}, {cn}>, "
                 f"&FromV<{s.name}, {cn}>, &Release{s.name}}},")
    c.append("};")
    c.append("}  // namespace")
    c.append("const TypeOps& GetTypeOps(TypeId id) { return kOps[static_cast<int>(id)]; }")
    c += ["}  // namespace crewsim::msg::cyclonedds", ""]
    write(os.path.join(out_dir, "cyclonedds", "crewsim_cyclonedds", "convert.h"), "\n".join(h))
    write(os.path.join(out_dir, "cyclonedds", "convert.cc"), "\n".join(c))


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    # Only touch the file when it changes, so dependent objects do not rebuild.
    if os.path.exists(path):
        with open(path) as f:
            if f.read() == text:
                return
    with open(path, "w") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("idl", nargs="+")
    args = ap.parse_args()
    files = []
    all_structs = []
    for path in args.idl:
        items = parse(path)
        fname = os.path.basename(path)
        with open(path) as f:
            includes = re.findall(r'#include\s+"(\w+\.idl)"', f.read())
        files.append(fname)
        write(os.path.join(args.out, "neutral", "crewsim", "msg", fname[:-4] + ".h"),
              gen_neutral_header(fname, items, includes))
        all_structs += [it for it in items if isinstance(it, Struct)]
    write(os.path.join(args.out, "neutral", "crewsim", "msg", "types.h"),
          gen_types_header(files, all_structs))
    write(os.path.join(args.out, "neutral", "types.cc"), gen_neutral_impl(all_structs))
    gen_fast(files, all_structs, args.out)
    gen_cyclone(files, all_structs, args.out)


if __name__ == "__main__":
    main()
