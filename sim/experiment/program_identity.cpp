// SPDX-License-Identifier: MIT
#include "sim/experiment/program_identity.hpp"

#include <elf.h>
#include <fmt/core.h>
#include <link.h>

#include <cstdint>
#include <cstring>
#include <string_view>

#include "sim/io/input_file.hpp"

namespace sim::experiment {
namespace {

/// The main program's NT_GNU_BUILD_ID note, found through the loader's program headers (the
/// first object dl_iterate_phdr reports is the executable).
int find_build_id(dl_phdr_info* info, std::size_t /*size*/, void* out_v) {
  auto* out = static_cast<std::string*>(out_v);
  for (ElfW(Half) i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
    const unsigned char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      ElfW(Nhdr) n;
      std::memcpy(&n, p, sizeof n);
      const unsigned char* name = p + sizeof n;
      const unsigned char* desc = name + ((n.n_namesz + 3U) & ~3U);
      if (desc + n.n_descsz > end) break;
      if (n.n_type == NT_GNU_BUILD_ID && n.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        *out = "build-id:";
        for (ElfW(Word) k = 0; k < n.n_descsz; ++k) *out += fmt::format("{:02x}", desc[k]);
        return 1;
      }
      p = desc + ((n.n_descsz + 3U) & ~3U);
    }
  }
  return 1;  // only the executable
}

std::string compute_identity() {
  std::string id;
  dl_iterate_phdr(find_build_id, &id);
  if (!id.empty()) return id;
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : io::read_text_file("/proc/self/exe", std::size_t{1} << 40U)) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

}  // namespace

const std::string& program_identity() {
  static const std::string id = compute_identity();
  return id;
}

}  // namespace sim::experiment
