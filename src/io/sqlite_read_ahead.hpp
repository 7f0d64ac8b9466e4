#pragma once
// An sqlite3 VFS that reads the main database file ahead in blocks. SQLite asks its VFS for one page (4 KiB) at a
// time, so scanning a multi-GiB bag costs a system call per page; the leaf pages of a table filled in insertion
// order (rosbag2's messages) lie mostly in file order, and serving them from a block read once makes the scan
// about as cheap as the copy itself. With PRAGMA mmap_size above 0, SQLite takes its pages in place from the
// blocks (xFetch) instead of copying each out of one: the file's bytes are copied once, by the read. Only a main
// database opened read-only is read ahead; every other call goes to the default VFS unchanged, and the blocks
// SQLite holds no page of are dropped whenever the file's lock changes (another process may have written in
// between).
namespace imutk::io::detail {

// The VFS's name for sqlite3_open_v2, registered (not as the default) on first use.
[[nodiscard]] const char* sqlite_read_ahead_vfs();

}  // namespace imutk::io::detail
