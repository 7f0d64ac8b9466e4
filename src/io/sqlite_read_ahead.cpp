#include "sqlite_read_ahead.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <new>
#include <vector>

namespace imutk::io::detail {
namespace {

constexpr const char* vfs_name = "imutk-read-ahead";
// A multiple of the largest page size (64 KiB), so that blocks start on page boundaries and no page straddles two.
constexpr sqlite3_int64 block_size = sqlite3_int64{256} << 10;
// Enough for the leaf pages being scanned and the interior pages above them, which lie elsewhere in the file.
constexpr std::size_t block_count = 4;

// A block-aligned run of the file read in one call; `fetched`: pages SQLite holds in place from it (it is kept).
struct Block {
  std::vector<char> bytes;
  sqlite3_int64 start = -1, length = 0;  // length 0: empty
  int fetched = 0;
  std::uint64_t used = 0;  // for least-recently-used replacement
};

// The file as SQLite holds it: our fields, then (at real_offset) the default VFS's own file object.
struct File {
  sqlite3_file base;  // first, so that SQLite's sqlite3_file* is a File*
  sqlite3_file* real = nullptr;
  bool read_ahead = false;  // the main database, opened read-only
  sqlite3_int64 size = -1;  // its size when last asked (-1: ask again; the lock changed, it may have changed)
  std::array<Block, block_count> blocks;
  std::uint64_t uses = 0;
};
constexpr int real_offset = static_cast<int>((sizeof(File) + 15) / 16 * 16);

File& own(sqlite3_file* file) { return *reinterpret_cast<File*>(file); }
sqlite3_file* real(sqlite3_file* file) { return own(file).real; }
const sqlite3_io_methods& methods_of(sqlite3_file* file) { return *real(file)->pMethods; }
sqlite3_vfs* real(sqlite3_vfs* vfs) { return static_cast<sqlite3_vfs*>(vfs->pAppData); }

// The lock changed (another process may have written in between): the blocks SQLite holds no page of are
// dropped, and the size is asked again.
void lock_changed(sqlite3_file* file) {
  File& f = own(file);
  f.size = -1;
  for (Block& block : f.blocks)
    if (block.fetched == 0) block.length = 0;
}

// The block holding bytes [offset, offset + amount), read now if need be into the least recently used block
// that SQLite holds no page of; null when the bytes are not all in the file or cross a block boundary, or every
// block is held, or the read fails: the caller then reads through the default VFS.
Block* block_for(sqlite3_file* file, sqlite3_int64 offset, int amount) {
  File& f = own(file);
  const sqlite3_int64 start = offset / block_size * block_size;
  if (!f.read_ahead || offset < 0 || offset + amount > start + block_size) return nullptr;
  for (Block& block : f.blocks)
    if (block.length > 0 && block.start == start && offset + amount <= start + block.length) {
      block.used = ++f.uses;
      return &block;
    }
  if (f.size < 0 && methods_of(file).xFileSize(f.real, &f.size) != SQLITE_OK) f.size = -1;
  if (offset + amount > f.size) return nullptr;
  Block* free = nullptr;
  for (Block& block : f.blocks)
    if (block.fetched == 0 && (!free || block.used < free->used)) free = &block;
  if (!free) return nullptr;
  free->length = 0;
  const sqlite3_int64 length = std::min(block_size, f.size - start);
  free->bytes.resize(static_cast<std::size_t>(block_size));
  if (methods_of(file).xRead(f.real, free->bytes.data(), static_cast<int>(length), start) != SQLITE_OK) return nullptr;
  free->start = start;
  free->length = length;
  free->used = ++f.uses;
  return free;
}

// A page copied from its block: a system call per block instead of one per page (SQLite asks for one page at a
// time). Used for page 1 and whenever SQLite does not fetch.
int read(sqlite3_file* file, void* out, int amount, sqlite3_int64 offset) {
  if (const Block* block = block_for(file, offset, amount)) {
    std::memcpy(out, block->bytes.data() + (offset - block->start), static_cast<std::size_t>(amount));
    return SQLITE_OK;
  }
  return methods_of(file).xRead(real(file), out, amount, offset);  // short reads and errors as SQLite expects them
}

// A page read in place from its block, without the copy (SQLite's memory-mapped I/O interface, I/O methods v3:
// used once PRAGMA mmap_size is above 0, though nothing is mapped); SQLite hands it back through unfetch().
int fetch(sqlite3_file* file, sqlite3_int64 offset, int amount, void** pointer) {
  *pointer = nullptr;  // "not available": SQLite then reads
  if (Block* block = block_for(file, offset, amount)) {
    ++block->fetched;
    *pointer = block->bytes.data() + (offset - block->start);
  }
  return SQLITE_OK;
}

int unfetch(sqlite3_file* file, sqlite3_int64 offset, void* pointer) {
  File& f = own(file);
  for (Block& block : f.blocks)
    if (pointer == nullptr) {
      if (block.fetched == 0) block.length = 0;  // SQLite drops every mapping (it holds none then)
    } else if (block.length > 0 && offset >= block.start && offset < block.start + block.length &&
               pointer == block.bytes.data() + (offset - block.start)) {  // the page fetch() handed out
      --block.fetched;
      break;
    }
  return SQLITE_OK;
}

int close(sqlite3_file* file) {
  File& f = own(file);
  sqlite3_file* inner = real(file);
  const int status = inner->pMethods ? inner->pMethods->xClose(inner) : SQLITE_OK;
  f.~File();
  return status;
}

const sqlite3_io_methods io_methods = {
    3,
    close,
    read,
    [](sqlite3_file* f, const void* data, int amount, sqlite3_int64 offset) {
      lock_changed(f);
      return methods_of(f).xWrite(real(f), data, amount, offset);
    },
    [](sqlite3_file* f, sqlite3_int64 size) {
      lock_changed(f);
      return methods_of(f).xTruncate(real(f), size);
    },
    [](sqlite3_file* f, int flags) { return methods_of(f).xSync(real(f), flags); },
    [](sqlite3_file* f, sqlite3_int64* size) { return methods_of(f).xFileSize(real(f), size); },
    [](sqlite3_file* f, int lock) {
      lock_changed(f);
      return methods_of(f).xLock(real(f), lock);
    },
    [](sqlite3_file* f, int lock) {
      lock_changed(f);
      return methods_of(f).xUnlock(real(f), lock);
    },
    [](sqlite3_file* f, int* reserved) { return methods_of(f).xCheckReservedLock(real(f), reserved); },
    [](sqlite3_file* f, int op, void* argument) { return methods_of(f).xFileControl(real(f), op, argument); },
    [](sqlite3_file* f) { return methods_of(f).xSectorSize(real(f)); },
    [](sqlite3_file* f) { return methods_of(f).xDeviceCharacteristics(real(f)); },
    [](sqlite3_file* f, int page, int page_size, int extend, void volatile** memory) {
      return methods_of(f).iVersion >= 2 ? methods_of(f).xShmMap(real(f), page, page_size, extend, memory)
                                         : SQLITE_IOERR_SHMMAP;
    },
    [](sqlite3_file* f, int offset, int n, int flags) {
      return methods_of(f).iVersion >= 2 ? methods_of(f).xShmLock(real(f), offset, n, flags) : SQLITE_IOERR_SHMLOCK;
    },
    [](sqlite3_file* f) {
      if (methods_of(f).iVersion >= 2) methods_of(f).xShmBarrier(real(f));
    },
    [](sqlite3_file* f, int remove) {
      return methods_of(f).iVersion >= 2 ? methods_of(f).xShmUnmap(real(f), remove) : SQLITE_OK;
    },
    fetch,
    unfetch,
};

int open(sqlite3_vfs* vfs, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
  File* f = new (file) File;
  f->real = reinterpret_cast<sqlite3_file*>(reinterpret_cast<char*>(file) + real_offset);
  f->real->pMethods = nullptr;
  const int status = real(vfs)->xOpen(real(vfs), name, f->real, flags, out_flags);
  // Only when nothing is written through this connection: the blocks serve reads alone.
  f->read_ahead = (flags & SQLITE_OPEN_MAIN_DB) && (flags & SQLITE_OPEN_READONLY);
  // SQLite calls xClose exactly when pMethods is set, also after a failed open.
  if (f->real->pMethods) {
    f->base.pMethods = &io_methods;
  } else {
    f->~File();
    file->pMethods = nullptr;
  }
  return status;
}

sqlite3_vfs make_vfs() {
  sqlite3_vfs* inner = sqlite3_vfs_find(nullptr);
  sqlite3_vfs vfs{};
  vfs.iVersion = 2;
  vfs.szOsFile = real_offset + inner->szOsFile;
  vfs.mxPathname = inner->mxPathname;
  vfs.zName = vfs_name;
  vfs.pAppData = inner;
  vfs.xOpen = open;
  vfs.xDelete = [](sqlite3_vfs* v, const char* name, int sync) { return real(v)->xDelete(real(v), name, sync); };
  vfs.xAccess = [](sqlite3_vfs* v, const char* name, int flags, int* result) {
    return real(v)->xAccess(real(v), name, flags, result);
  };
  vfs.xFullPathname = [](sqlite3_vfs* v, const char* name, int size, char* out) {
    return real(v)->xFullPathname(real(v), name, size, out);
  };
  vfs.xDlOpen = [](sqlite3_vfs* v, const char* name) { return real(v)->xDlOpen(real(v), name); };
  vfs.xDlError = [](sqlite3_vfs* v, int size, char* message) { real(v)->xDlError(real(v), size, message); };
  vfs.xDlSym = [](sqlite3_vfs* v, void* library, const char* symbol) {
    return real(v)->xDlSym(real(v), library, symbol);
  };
  vfs.xDlClose = [](sqlite3_vfs* v, void* library) { real(v)->xDlClose(real(v), library); };
  vfs.xRandomness = [](sqlite3_vfs* v, int size, char* out) { return real(v)->xRandomness(real(v), size, out); };
  vfs.xSleep = [](sqlite3_vfs* v, int microseconds) { return real(v)->xSleep(real(v), microseconds); };
  vfs.xCurrentTime = [](sqlite3_vfs* v, double* now) { return real(v)->xCurrentTime(real(v), now); };
  vfs.xGetLastError = [](sqlite3_vfs* v, int size, char* out) { return real(v)->xGetLastError(real(v), size, out); };
  vfs.xCurrentTimeInt64 = [](sqlite3_vfs* v, sqlite3_int64* now) {
    return real(v)->iVersion >= 2 ? real(v)->xCurrentTimeInt64(real(v), now) : SQLITE_ERROR;
  };
  return vfs;
}

}  // namespace

const char* sqlite_read_ahead_vfs() {
  static sqlite3_vfs vfs = make_vfs();
  static std::once_flag registered;
  std::call_once(registered, [] { sqlite3_vfs_register(&vfs, 0); });
  return vfs_name;
}

}  // namespace imutk::io::detail
