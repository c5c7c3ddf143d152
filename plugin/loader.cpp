#include "plugin/loader.hpp"

#include <dlfcn.h>
#include <elf.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/plugin.hpp"
#include "planners/registry.hpp"

namespace vomcts {

namespace fs = std::filesystem;

namespace {

std::deque<LoadedPlugin>& plugins() {
  static std::deque<LoadedPlugin> loaded;  // entries never move
  return loaded;
}

std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

/// Reads `n` bytes at `offset` of `in` into `out`; false when the file is shorter.
bool read_at(std::ifstream& in, std::uint64_t offset, void* out, std::size_t n) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
  return static_cast<std::size_t>(in.gcount()) == n;
}

/// Checks that every part of the ELF file the loader maps (its program
/// headers' segments) and its section header table lie inside the file's
/// `size` bytes. A truncated copy passes the 4-byte magic check, and
/// dlopen maps its missing tail anyway: the first touch of it is a SIGBUS
/// with no message. Throws naming `shown`.
void check_elf_extent(std::ifstream& in, std::uint64_t size, const std::string& shown) {
  const std::string cut = detail::concat("plugin ", shown, ": a truncated or damaged shared library (");
  const std::string hint = "): rebuild it, or copy it again";
  Elf64_Ehdr eh{};
  VOMCTS_CHECK(read_at(in, 0, &eh, sizeof eh), cut, "shorter than an ELF header, ", size, " bytes", hint);
  VOMCTS_CHECK(eh.e_ident[EI_CLASS] == ELFCLASS64, "plugin ", shown,
               ": not a 64-bit shared library (ELF class ", int{eh.e_ident[EI_CLASS]}, ")");
  auto within = [&](std::uint64_t offset, std::uint64_t count, std::uint64_t each) {
    return each != 0 && count <= size / each && offset <= size - count * each;
  };
  VOMCTS_CHECK(eh.e_phnum == 0 || (eh.e_phentsize == sizeof(Elf64_Phdr) &&
                                   within(eh.e_phoff, eh.e_phnum, sizeof(Elf64_Phdr))),
               cut, "its program headers lie beyond its ", size, " bytes", hint);
  for (std::uint16_t i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    VOMCTS_CHECK(read_at(in, eh.e_phoff + std::uint64_t{i} * sizeof ph, &ph, sizeof ph), cut,
                 "program header ", i, " cut off", hint);
    VOMCTS_CHECK(ph.p_filesz <= size && ph.p_offset <= size - ph.p_filesz, cut, "segment ", i,
                 " needs bytes up to ", ph.p_offset + ph.p_filesz, ", the file has ", size, hint);
  }
  VOMCTS_CHECK(eh.e_shnum == 0 || within(eh.e_shoff, eh.e_shnum, eh.e_shentsize), cut,
               "its section headers lie beyond its ", size, " bytes", hint);
}

/// The file's hash after checking it starts like an ELF file (a text file
/// or an archive gets "not a shared library" instead of dlerror's guess,
/// "invalid ELF header", "file too short") and is whole (check_elf_extent).
std::string read_plugin_file(const std::string& path, const std::string& shown) {
  std::ifstream in(path, std::ios::binary);
  VOMCTS_CHECK(in, "plugin ", shown, ": cannot be read");
  Fnv1a64 h;
  std::string head;
  std::uint64_t size = 0;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    const std::streamsize n = in.gcount();
    if (head.size() < 4) head.append(buf, static_cast<std::size_t>(std::min<std::streamsize>(n, 4)));
    for (std::streamsize i = 0; i < n; ++i) h.add_byte(static_cast<unsigned char>(buf[i]));
    size += static_cast<std::uint64_t>(n);
  }
  VOMCTS_CHECK(head.compare(0, 4, "\x7f" "ELF") == 0, "plugin ", shown,
               ": not a shared library (no ELF header); give the .so file the plugin's build made");
  check_elf_extent(in, size, shown);
  return hex64(h.value());
}

/// Where a declared text is shown raw (`vomcts planners`, errors): one line
/// of printable text. Empty when `text` is, else what is wrong.
std::string text_problem(const std::string& text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return detail::concat("contains control character 0x", hex64(static_cast<unsigned char>(c)).substr(14),
                            " (one line of printable text)");
  return "";
}

/// A parameter name as `--set NAME=VALUE`, grid keys ("k=v,k=v") and row
/// fields can carry it: a letter, then letters, digits and _.
bool is_parameter_name(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// What is wrong with a plugin planner's declared texts ("" when nothing):
/// its doc, its parameters' names, docs and choices.
std::string declaration_problem(const PlannerInfo& info) {
  const std::string planner = "planner '" + info.name + "'";
  if (const std::string p = text_problem(info.doc); !p.empty()) return planner + ": doc " + p;
  for (const ParamSpec& spec : info.params) {
    if (!is_parameter_name(spec.name))
      return detail::concat(planner, ": parameter name '", spec.name.substr(0, 64),
                            "' must be a letter, then letters, digits and _ (--set NAME=VALUE sets it)");
    const std::string param = planner + ": parameter '" + spec.name + "'";
    if (const std::string p = text_problem(spec.doc); !p.empty()) return param + ": doc " + p;
    if (const std::string p = text_problem(spec.default_value); !p.empty()) return param + ": default " + p;
    for (const std::string& c : spec.choices)
      if (const std::string p = text_problem(c); !p.empty()) return param + ": a choice " + p;
  }
  return "";
}

/// A plugin's planner: every call into the plugin's code is guarded, so
/// what it throws (a std::exception or anything else, `throw 42`) becomes a
/// vomcts::Error naming the planner, its plugin, the step and the episode
/// seed, never an abort.
class GuardedPlanner final : public Planner {
 public:
  GuardedPlanner(std::unique_ptr<Planner> inner, std::string planner, std::string file)
      : inner_(std::move(inner)), planner_(std::move(planner)), file_(std::move(file)) {}
  const std::string& name() const override { return inner_->name(); }
  void reset() override {
    guard("reset()", [&] { inner_->reset(); });
  }
  PlanResult plan(const Snapshot& snapshot, Rng& rng) override {
    PlanResult result;
    guard(detail::concat("plan() at step ", snapshot.step, " of seed ", snapshot.episode_seed), [&] { result = inner_->plan(snapshot, rng); });
    return result;
  }
  bool supports(Kinematics model) const override {
    bool yes = false;
    guard("supports()", [&] { yes = inner_->supports(model); });
    return yes;
  }

 private:
  template <class F>
  void guard(const std::string& call, F&& f) const {
    try {
      f();
    } catch (const std::exception& e) {
      throw Error(detail::concat("planner '", planner_, "' (plugin ", file_, "): ", call, " threw: ",
                                 e.what()));
    } catch (...) {
      throw Error(detail::concat("planner '", planner_, "' (plugin ", file_, "): ", call,
                                 " threw something that is not a std::exception"));
    }
  }
  std::unique_ptr<Planner> inner_;
  std::string planner_;
  std::string file_;
};

}  // namespace

std::string plugin_planner_problem(const PlannerInfo& info) {
  const std::string problem = registration_problem(info);
  return problem.empty() ? declaration_problem(info) : problem;
}

const LoadedPlugin& load_plugin(const std::string& path) {
  std::error_code ec;
  VOMCTS_CHECK(fs::exists(path, ec), "plugin ", path, ": file not found");
  VOMCTS_CHECK(fs::is_regular_file(path, ec), "plugin ", path, ": not a regular file");
  const std::string file = fs::canonical(path).string();
  // The same file, by any path: a symbolic link, a hard link or the file itself.
  for (const LoadedPlugin& p : plugins())
    if (p.file == file || fs::equivalent(p.file, file, ec)) return p;
  const std::string hash = read_plugin_file(file, path);

  // An absolute path: dlopen must not search the library path for it.
  // RTLD_LOCAL keeps each plugin's symbols (its own copy of vomcts::core) to itself.
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw Error(detail::concat("plugin ", path, ": not a loadable shared library: ",
                               why ? why : "dlopen failed"));
  }
  // From here on the library stays loaded even on error: code it ran
  // (static initialisers) may have left pointers into it behind.
  ::dlerror();
  void* symbol = ::dlsym(handle, kPluginEntrySymbol);
  VOMCTS_CHECK(symbol != nullptr, "plugin ", path, ": no symbol ", kPluginEntrySymbol,
               ": not a vomcts planner plugin (define its entry point with VOMCTS_PLUGIN(fn), "
               "core/plugin.hpp)");
  const auto entry = reinterpret_cast<VomctsPluginEntry>(symbol);

  PluginRegistrar registrar;
  VomctsPluginHandshake handshake{};
  handshake.host_abi_version = kPluginAbiVersion;
  handshake.host_fingerprint = plugin_abi_fingerprint();
  handshake.registrar = &registrar;
  entry(&handshake);
  const bool match = handshake.plugin_abi_version == kPluginAbiVersion &&
                     handshake.plugin_fingerprint == plugin_abi_fingerprint();
  if (!match) {
    const std::string built = handshake.plugin_version ? handshake.plugin_version : "?";
    throw Error(detail::concat(
        "plugin ", path, ": built against vomcts ", built, " headers with plugin ABI version ",
        handshake.plugin_abi_version, " (layout fingerprint ", hex64(handshake.plugin_fingerprint),
        "), but this vomcts ", kVersion, " has ABI version ", kPluginAbiVersion, " (fingerprint ",
        hex64(plugin_abi_fingerprint()), "): rebuild the plugin against this vomcts's headers"));
  }
  VOMCTS_CHECK(handshake.registered == 1, "plugin ", path, ": its entry point did not register");
  VOMCTS_CHECK(registrar.error.empty(), "plugin ", path, ": its registration threw: ", registrar.error);
  VOMCTS_CHECK(!registrar.planners().empty(), "plugin ", path, ": registers no planner");

  // All or none: every name is checked, against the registry and each other,
  // before the first is added.
  std::set<std::string> names;
  for (PlannerInfo& info : registrar.planners()) {
    info.plugin_file = file;
    info.plugin_hash = hash;
    const std::string problem = plugin_planner_problem(info);
    VOMCTS_CHECK(problem.empty(), "plugin ", path, ": ", problem);
    VOMCTS_CHECK(names.insert(info.name).second, "plugin ", path, ": registers planner '", info.name,
                 "' twice");
  }
  LoadedPlugin loaded{file, hash, {}};
  for (PlannerInfo& info : registrar.planners()) {
    loaded.planners.push_back(info.name);
    info.make = [make = std::move(info.make), name = info.name,
                 file](const Params& params) -> std::unique_ptr<Planner> {
      std::unique_ptr<Planner> planner = make(params);  // the registry reports what it throws
      if (!planner) return planner;
      return std::make_unique<GuardedPlanner>(std::move(planner), name, file);
    };
    register_planner(std::move(info));
  }
  plugins().push_back(std::move(loaded));
  return plugins().back();
}

void load_plugins(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) load_plugin(p);
}

const std::deque<LoadedPlugin>& loaded_plugins() { return plugins(); }

}  // namespace vomcts
