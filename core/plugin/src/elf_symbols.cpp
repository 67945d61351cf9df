// Reading .dynsym by hand (System V gABI, ELF-64): header, section headers, the SHT_DYNSYM
// section and the string table it links to (sh_link).
#include "elf_symbols.hpp"

#include <elf.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "opspace/math/error.hpp"

namespace opspace {

namespace {

#if defined(__x86_64__)
constexpr unsigned kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kHostMachine = EM_AARCH64;
#else
#error "elf_symbols: add this host's e_machine"
#endif
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kHostData = ELFDATA2LSB;
#else
constexpr unsigned char kHostData = ELFDATA2MSB;
#endif
// Far beyond any plugin's tables (libasan's .dynsym is ~100 kB): past it the file is refused.
constexpr std::uint64_t kMaxTable = 64u << 20;

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file), in_(file, std::ios::binary) {
    if (!in_) fail("cannot open it");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw PluginError(file_ + ": not a loadable shared library: " + why);
  }
  /// `n` bytes at `offset`, which must lie inside the file.
  std::string bytes(std::uint64_t offset, std::uint64_t n, const char* what) {
    if (n > kMaxTable) fail(std::string(what) + " of " + std::to_string(n) + " bytes");
    if (offset > size_ || n > size_ - offset)
      fail(std::string(what) + " beyond the end of the file");
    std::string b(n, '\0');
    in_.seekg(static_cast<std::streamoff>(offset));
    if (!in_.read(&b[0], static_cast<std::streamsize>(n)))
      fail(std::string("cannot read its ") + what);
    return b;
  }
  std::uint64_t size() const { return size_; }
  template <class T>
  T at(const std::string& b, std::uint64_t offset) const {
    T t;
    std::memcpy(&t, b.data() + offset, sizeof t);
    return t;
  }

 private:
  std::string file_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

Elf64_Ehdr header(Reader& r) {
  if (r.size() < sizeof(Elf64_Ehdr)) r.fail("not an ELF file (too short)");
  const std::string h = r.bytes(0, sizeof(Elf64_Ehdr), "ELF header");
  if (std::memcmp(h.data(), ELFMAG, SELFMAG) != 0) r.fail("not an ELF file");
  if (h[EI_CLASS] != ELFCLASS64) r.fail("a 32-bit ELF file, expected 64-bit");
  if (static_cast<unsigned char>(h[EI_DATA]) != kHostData) r.fail("ELF of the other byte order");
  const auto e = r.at<Elf64_Ehdr>(h, 0);
  if (e.e_type != ET_DYN)
    r.fail("ELF type " + std::to_string(e.e_type) + ", expected a shared object (ET_DYN)");
  if (e.e_machine != kHostMachine)
    r.fail("ELF machine " + std::to_string(e.e_machine) + ", this host's is " +
           std::to_string(kHostMachine));
  if (e.e_shentsize != sizeof(Elf64_Shdr)) r.fail("unexpected section header size");
  return e;
}

}  // namespace

std::vector<std::string> definedDynamicSymbols(const std::string& file) {
  Reader r(file);
  const Elf64_Ehdr e = header(r);
  const std::string sh =
      r.bytes(e.e_shoff, std::uint64_t{e.e_shnum} * sizeof(Elf64_Shdr), "section header table");
  for (unsigned i = 0; i < e.e_shnum; ++i) {
    const auto s = r.at<Elf64_Shdr>(sh, std::uint64_t{i} * sizeof(Elf64_Shdr));
    if (s.sh_type != SHT_DYNSYM) continue;
    if (s.sh_link >= e.e_shnum) r.fail(".dynsym links to no section");
    if (s.sh_entsize != sizeof(Elf64_Sym)) r.fail("unexpected .dynsym entry size");
    const auto strtab = r.at<Elf64_Shdr>(sh, std::uint64_t{s.sh_link} * sizeof(Elf64_Shdr));
    const std::string syms = r.bytes(s.sh_offset, s.sh_size, ".dynsym");
    const std::string names = r.bytes(strtab.sh_offset, strtab.sh_size, ".dynstr");
    std::vector<std::string> out;
    for (std::uint64_t o = 0; o + sizeof(Elf64_Sym) <= syms.size(); o += sizeof(Elf64_Sym)) {
      const auto sym = r.at<Elf64_Sym>(syms, o);
      if (sym.st_shndx == SHN_UNDEF || sym.st_name == 0) continue;
      if (sym.st_name >= names.size()) r.fail("a symbol name beyond .dynstr");
      const char* n = names.data() + sym.st_name;
      out.emplace_back(n, ::strnlen(n, names.size() - sym.st_name));
    }
    return out;
  }
  r.fail("no dynamic symbol table (.dynsym)");
}

}  // namespace opspace
