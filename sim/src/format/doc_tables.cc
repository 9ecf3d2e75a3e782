// The docs archive: walks the description over a default spec (one item per component map) and
// writes one Markdown table per struct: key, type, default, unit, meaning.
#include "format/doc_tables.h"

#include <set>
#include <typeindex>

#include "format/catalog.h"
#include "format/describe.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim::format {

namespace {

constexpr const char* kHeader =
    "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";

std::string Code(const std::string& s) { return "`" + s + "`"; }

std::string Need(const Key& k) { return k.required ? ", **required**" : ", optional"; }

std::string Unit(const Key& k) {
  if (!k.units_text.empty()) return std::string(k.units_text);
  if (k.units.empty() || k.units == "-") return "—";
  return std::string(k.units);
}

std::string Meaning(const Key& k) { return std::string(k.meaning.empty() ? k.doc : k.meaning); }

template <class E>
std::string ChoiceList() {
  const std::vector<std::string> names = NameList<E>();
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += Code(names[i]);
  }
  return s;
}

class DocArchive {
 public:
  explicit DocArchive(std::vector<DocTable>* out) : out_(out) {}

  void Begin(const std::string& id) {
    stack_.push_back(out_->size());
    out_->push_back({id, kHeader});
  }
  void End() { stack_.pop_back(); }

  void Number(const char* key, double& v, const Key& k) {
    Row(key, k, k.bounds.Describe("number"), FormatNumber(v));
  }
  template <class I>
  void Integer(const char* key, I& v, const Key& k) {
    FieldInfo info;
    info.type = FieldType::kInteger;
    SetRange(&info, k.bounds);
    Row(key, k, info.Expected().substr(3), std::to_string(v));  // "an integer ..." -> "integer"
  }
  void Flag(const char* key, bool& v, const Key& k) {
    Row(key, k, "`true` or `false`", Code(v ? "true" : "false"));
  }
  template <class E>
  void Choice(const char* key, E& v, const Key& k) {
    Row(key, k, ChoiceList<E>(), Code(std::string(ToName(v))));
  }
  void Text(const char* key, std::string& v, const Key& k) { Row(key, k, "string", v); }
  template <std::size_t N>
  void Vector(const char* key, std::array<double, N>&, const Key& k,
              const std::array<const char*, N>&) {
    Row(key, k, "", "");
  }
  void Special(const char* key, const Key& k) {
    if (documented_.count(Current().id + "." + key)) return;  // a second form of a key
    Row(key, k, k.units.empty() ? "" : k.bounds.Describe("number"), "");
  }
  template <class T>
  void Section(const char* key, T& obj, const Key& k) {
    Row(key, k, "map", "—", true);
    if (!tabled_.insert(std::type_index(typeid(T))).second) return;
    Nested(key, [&] { Describe(*this, obj); });
  }
  template <class T, class F>
  void Section(const char* key, T&, const Key& k, F body) {
    Row(key, k, "map", "—", true);
    Nested(key, body);
  }
  template <class T>
  void OptionalSection(const char* key, T& obj, bool&, const Key& k, const Inactive&) {
    Section(key, obj, k);
  }
  template <class T>
  void Components(const char* key, std::vector<T>& items, const Key& k) {
    Row(key, k, "map of components", "none", true);
    Nested(key, [&] { Describe(*this, items.front()); });
  }
  template <class T>
  void Sequence(const char* key, std::vector<T>& items, const Key& k, const T&) {
    Row(key, k, "sequence", "—", true);
    Nested(key, [&] { Describe(*this, items.front()); });
  }
  template <class F>
  void When(bool, const Inactive&, F body) {
    body();
  }
  template <class E>
  void Forms(E&, const FormsText&, const std::vector<Form<E>>& forms) {
    for (const auto& form : forms) {
      Current().text += "| *" + std::string(form.label) + ":* | | | | |\n";
      form.keys();
    }
  }
  template <class F>
  void Check(bool, const char*, F) {}
  template <class T>
  void Convert(T&) {}

 private:
  DocTable& Current() { return (*out_)[stack_.back()]; }

  void Row(const std::string& key, const Key& k, const std::string& type,
           const std::string& default_value, bool map = false) {
    documented_.insert(Current().id + "." + key);
    std::string t = k.type_text.empty() ? type : std::string(k.type_text);
    // A type text that says itself when the key is needed is taken as written.
    if (t.find("required") == std::string::npos) t += Need(k);
    std::string d(k.default_text);
    if (d.empty()) d = k.required || default_value.empty() ? "—" : default_value;
    Current().text += "| " + Code(key) + " | " + t + " | " + d + " | " + (map ? "—" : Unit(k)) +
                      " | " + Meaning(k) + " |\n";
  }

  template <class F>
  void Nested(const std::string& key, F body) {
    const std::string id = Current().id == "top" ? key : Current().id + "." + key;
    Begin(id);
    body();
    End();
  }

  std::vector<DocTable>* out_;
  std::vector<std::size_t> stack_;
  std::set<std::type_index> tabled_;
  std::set<std::string> documented_;
};

}  // namespace

std::vector<DocTable> DocTables() {
  ProblemSpec p = PrototypeSpec();
  std::vector<DocTable> tables;
  DocArchive archive(&tables);
  archive.Begin("top");
  Describe(archive, p);
  archive.End();
  return tables;
}

std::string WithDocTables(const std::string& doc, std::vector<std::string>* missing) {
  std::string out = doc;
  for (const DocTable& t : DocTables()) {
    const std::string open = "<!-- format-table: " + t.id + " -->\n";
    const std::string close = "<!-- /format-table -->";
    const std::size_t begin = out.find(open);
    const std::size_t end = begin == std::string::npos ? begin : out.find(close, begin);
    if (begin == std::string::npos || end == std::string::npos) {
      missing->push_back(t.id);
      continue;
    }
    out.replace(begin + open.size(), end - begin - open.size(), t.text);
  }
  return out;
}

}  // namespace touchdown::sim::format
