#include "python/ode_imports.h"

#include <elf.h>
#include <link.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <map>
#include <mutex>
#include <string>

#include "engine/math/libm_interposition.h"

extern "C" int dRandInt(int n);

namespace forage::python {

namespace {

struct Binding {
  std::map<std::string, void*> wanted;  // name -> forage's definition
  std::map<std::string, bool> bound;
  bool found_ode = false;
  std::string problem;
};

uintptr_t Absolute(uintptr_t value, uintptr_t base) {
  // glibc relocates the pointers of a loaded object's dynamic section; others may not.
  return value < base ? value + base : value;
}

// Rewrites one slot, opening its page for writing when it lies in read-only memory (RELRO).
bool Rewrite(void** slot, void* to) {
  const uintptr_t page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  void* start = reinterpret_cast<void*>(reinterpret_cast<uintptr_t>(slot) & ~(page - 1));
  if (mprotect(start, page, PROT_READ | PROT_WRITE) != 0) return false;
  *slot = to;
  mprotect(start, page, PROT_READ);  // the slots live in RELRO or .got.plt: read-only is right
  return *slot == to;
}

int Visit(dl_phdr_info* info, size_t, void* data) {
  auto& b = *static_cast<Binding*>(data);
  if (info->dlpi_name == nullptr || std::strstr(info->dlpi_name, "/libode.so") == nullptr) return 0;
  b.found_ode = true;
  const uintptr_t base = info->dlpi_addr;
  const ElfW(Dyn)* dynamic = nullptr;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    if (info->dlpi_phdr[i].p_type == PT_DYNAMIC)
      dynamic = reinterpret_cast<const ElfW(Dyn)*>(base + info->dlpi_phdr[i].p_vaddr);
  }
  if (dynamic == nullptr) {
    b.problem = "libode has no dynamic section";
    return 1;
  }
  uintptr_t jmprel = 0, pltrelsz = 0, rela = 0, relasz = 0, symtab = 0, strtab = 0;
  for (const ElfW(Dyn)* d = dynamic; d->d_tag != DT_NULL; ++d) {
    switch (d->d_tag) {
      case DT_JMPREL:
        jmprel = Absolute(d->d_un.d_ptr, base);
        break;
      case DT_PLTRELSZ:
        pltrelsz = d->d_un.d_val;
        break;
      case DT_RELA:
        rela = Absolute(d->d_un.d_ptr, base);
        break;
      case DT_RELASZ:
        relasz = d->d_un.d_val;
        break;
      case DT_SYMTAB:
        symtab = Absolute(d->d_un.d_ptr, base);
        break;
      case DT_STRTAB:
        strtab = Absolute(d->d_un.d_ptr, base);
        break;
      default:
        break;
    }
  }
  if (symtab == 0 || strtab == 0) {
    b.problem = "libode's dynamic section has no symbol table";
    return 1;
  }
  const auto* symbols = reinterpret_cast<const ElfW(Sym)*>(symtab);
  const char* names = reinterpret_cast<const char*>(strtab);
  auto bind_all = [&](uintptr_t table, uintptr_t size) {
    const auto* r = reinterpret_cast<const ElfW(Rela)*>(table);
    for (size_t i = 0; table != 0 && i < size / sizeof(ElfW(Rela)); ++i) {
      const auto type = ELF64_R_TYPE(r[i].r_info);
      if (type != R_X86_64_JUMP_SLOT && type != R_X86_64_GLOB_DAT) continue;
      const std::string name = names + symbols[ELF64_R_SYM(r[i].r_info)].st_name;
      const auto want = b.wanted.find(name);
      if (want == b.wanted.end()) continue;
      if (!Rewrite(reinterpret_cast<void**>(base + r[i].r_offset), want->second)) {
        b.problem = "cannot rewrite libode's slot for " + name;
        return;
      }
      b.bound[name] = true;
    }
  };
  bind_all(jmprel, pltrelsz);
  bind_all(rela, relasz);
  return 1;
}

}  // namespace

Status BindOdeImports() {
  static std::mutex once_mutex;
  static Status done = Status::Internal("not yet bound");
  std::lock_guard<std::mutex> hold(once_mutex);
  if (done.ok()) return done;
  Binding b;
  constexpr LibmImport kAll[] = {LibmImport::kAtan2, LibmImport::kSincos, LibmImport::kAcos,
                                 LibmImport::kAsin,  LibmImport::kAcosf,  LibmImport::kAsinf};
  for (LibmImport f : kAll) b.wanted[Name(f)] = InterposedAddress(f);
  b.wanted["dRandInt"] = reinterpret_cast<void*>(&dRandInt);
  dl_iterate_phdr(&Visit, &b);
  if (!b.found_ode) return Status::Internal("libode is not loaded in this process");
  if (!b.problem.empty()) return Status::Internal(b.problem);
  // libode 0.16 imports the first two on every simulation; a missing slot for any of the
  // seven means another libode, whose calls could escape.
  for (const auto& [name, address] : b.wanted) {
    if (!b.bound[name])
      return Status::Internal("libode has no import slot for " + name + ": another ODE build?");
  }
  DeclareLibmImportsBoundInOde();
  done = Status::Ok();
  return done;
}

}  // namespace forage::python
