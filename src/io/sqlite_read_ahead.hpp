#pragma once
// An sqlite3 VFS that reads the main database file ahead in blocks. SQLite asks its VFS for one page (4 KiB) at a
// time, so scanning a multi-GiB bag costs a system call per page; the leaf pages of a table filled in insertion
// order (rosbag2's messages) lie mostly in file order, and serving them from a block read once makes the scan
// about as cheap as the copy itself. Every other call goes to the default VFS unchanged; journals and WAL files
// are not read ahead, and the block is dropped whenever the file's lock changes (another process may have
// written in between).
namespace imutk::io::detail {

// The VFS's name for sqlite3_open_v2, registered (not as the default) on first use.
[[nodiscard]] const char* sqlite_read_ahead_vfs();

}  // namespace imutk::io::detail
