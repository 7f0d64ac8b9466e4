#include "sqlite_read_ahead.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <new>
#include <vector>

namespace imutk::io::detail {
namespace {

constexpr const char* vfs_name = "imutk-read-ahead";
constexpr sqlite3_int64 block_size = 256 << 10;

// The file as SQLite holds it: our fields, then (at real_offset) the default VFS's own file object.
struct File {
  sqlite3_file base;  // first, so that SQLite's sqlite3_file* is a File*
  sqlite3_file* real = nullptr;
  bool read_ahead = false;
  std::vector<char> block;
  sqlite3_int64 start = 0, length = 0;  // the file bytes held in `block`
};
constexpr int real_offset = static_cast<int>((sizeof(File) + 15) / 16 * 16);

File& own(sqlite3_file* file) { return *reinterpret_cast<File*>(file); }
sqlite3_file* real(sqlite3_file* file) { return own(file).real; }
const sqlite3_io_methods& methods_of(sqlite3_file* file) { return *real(file)->pMethods; }
sqlite3_vfs* real(sqlite3_vfs* vfs) { return static_cast<sqlite3_vfs*>(vfs->pAppData); }
void drop_block(sqlite3_file* file) { own(file).length = 0; }

int read(sqlite3_file* file, void* out, int amount, sqlite3_int64 offset) {
  File& f = own(file);
  if (f.read_ahead && amount < block_size) {
    if (offset < f.start || offset + amount > f.start + f.length) {
      sqlite3_int64 size = 0;
      f.length = 0;
      if (methods_of(file).xFileSize(f.real, &size) == SQLITE_OK && offset + amount <= size) {
        const sqlite3_int64 length = std::min(block_size, size - offset);
        f.block.resize(static_cast<std::size_t>(block_size));
        if (methods_of(file).xRead(f.real, f.block.data(), static_cast<int>(length), offset) == SQLITE_OK) {
          f.start = offset;
          f.length = length;
        }
      }
    }
    if (offset >= f.start && offset + amount <= f.start + f.length) {
      std::memcpy(out, f.block.data() + (offset - f.start), static_cast<std::size_t>(amount));
      return SQLITE_OK;
    }
  }
  return methods_of(file).xRead(f.real, out, amount, offset);  // short reads and errors as SQLite expects them
}

int close(sqlite3_file* file) {
  sqlite3_file* inner = real(file);
  const int status = inner->pMethods ? inner->pMethods->xClose(inner) : SQLITE_OK;
  own(file).~File();
  return status;
}

const sqlite3_io_methods io_methods = {
    3,
    close,
    read,
    [](sqlite3_file* f, const void* data, int amount, sqlite3_int64 offset) {
      drop_block(f);
      return methods_of(f).xWrite(real(f), data, amount, offset);
    },
    [](sqlite3_file* f, sqlite3_int64 size) {
      drop_block(f);
      return methods_of(f).xTruncate(real(f), size);
    },
    [](sqlite3_file* f, int flags) { return methods_of(f).xSync(real(f), flags); },
    [](sqlite3_file* f, sqlite3_int64* size) { return methods_of(f).xFileSize(real(f), size); },
    [](sqlite3_file* f, int lock) {
      drop_block(f);
      return methods_of(f).xLock(real(f), lock);
    },
    [](sqlite3_file* f, int lock) {
      drop_block(f);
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
    [](sqlite3_file* f, sqlite3_int64 offset, int amount, void** pointer) {
      if (methods_of(f).iVersion >= 3) return methods_of(f).xFetch(real(f), offset, amount, pointer);
      *pointer = nullptr;  // "no mapping": SQLite then reads
      return SQLITE_OK;
    },
    [](sqlite3_file* f, sqlite3_int64 offset, void* pointer) {
      return methods_of(f).iVersion >= 3 ? methods_of(f).xUnfetch(real(f), offset, pointer) : SQLITE_OK;
    },
};

int open(sqlite3_vfs* vfs, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
  File* f = new (file) File;
  f->real = reinterpret_cast<sqlite3_file*>(reinterpret_cast<char*>(file) + real_offset);
  f->real->pMethods = nullptr;
  f->read_ahead = (flags & SQLITE_OPEN_MAIN_DB) != 0;
  const int status = real(vfs)->xOpen(real(vfs), name, f->real, flags, out_flags);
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
