/*
 * atomic_file.c - temporary file, fsync, rename.
 */
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "errmsg.h"

static int join_path(char *out, size_t size, const char *dir, const char *name,
		     const char *suffix)
{
	int n;

	if (dir[0] == '\0')
		n = snprintf(out, size, "%s%s", name, suffix);
	else
		n = snprintf(out, size, "%s/%s%s", dir, name, suffix);
	return (n < 0 || (size_t)n >= size) ? -1 : 0;
}

/* O_EXCL so that a file planted under the temporary name (or a symlink) is
 * never written through; a leftover of our own pid is removed once. */
static int create_exclusive(const char *path)
{
	int fd;

	fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
	if (fd < 0 && errno == EEXIST) {
		if (unlink(path) != 0)
			return -1;
		fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
	}
	return fd;
}

int report_file_open(struct report_file *f, const char *dir, const char *name,
		     char *err, size_t len)
{
	char suffix[32];
	int fd;

	f->fp = NULL;
	f->path[0] = '\0';
	f->tmp_path[0] = '\0';
	if (!dir || !name || name[0] == '\0') {
		report_errf(err, len, "no folder or file name given");
		return -1;
	}
	snprintf(suffix, sizeof(suffix), ".tmp.%ld", (long)getpid());
	if (join_path(f->path, sizeof(f->path), dir, name, "") != 0 ||
	    join_path(f->tmp_path, sizeof(f->tmp_path), dir, name, suffix) !=
		    0) {
		/* Not the path itself: it would crowd out the reason. */
		report_errf(err, len, "%s in a %zu-byte folder name: %s", name,
			    strlen(dir), strerror(ENAMETOOLONG));
		return -1;
	}

	fd = create_exclusive(f->tmp_path);
	if (fd < 0) {
		report_errf(err, len, "cannot create %s: %s", f->tmp_path,
			    strerror(errno));
		return -1;
	}
	f->fp = fdopen(fd, "wb");
	if (!f->fp) {
		int saved = errno;

		close(fd);
		unlink(f->tmp_path);
		report_errf(err, len, "cannot open %s: %s", f->tmp_path,
			    strerror(saved));
		return -1;
	}
	return 0;
}

int report_file_commit(struct report_file *f, char *err, size_t len)
{
	const char *what;
	int saved;

	if (!f->fp) {
		report_errf(err, len, "%s: %s", f->path, strerror(EBADF));
		return -1;
	}

	errno = 0;
	what = "cannot write";
	if (fflush(f->fp) != 0 || ferror(f->fp))
		goto fail;
	what = "cannot sync";
	if (fsync(fileno(f->fp)) != 0)
		goto fail;
	what = "cannot close";
	if (fclose(f->fp) != 0) {
		f->fp = NULL;
		goto fail;
	}
	f->fp = NULL;
	what = "cannot rename into";
	if (rename(f->tmp_path, f->path) != 0)
		goto fail;
	return 0;

fail:
	/* An error recorded by an earlier buffered write may have left errno
	 * at 0; call it an I/O error then. */
	saved = errno ? errno : EIO;
	report_file_discard(f);
	report_errf(err, len, "%s %s: %s", what, f->path, strerror(saved));
	return -1;
}

void report_file_discard(struct report_file *f)
{
	if (f->fp) {
		fclose(f->fp);
		f->fp = NULL;
	}
	if (f->tmp_path[0] != '\0')
		unlink(f->tmp_path);
	f->tmp_path[0] = '\0';
}

int report_file_write_all(const char *dir, const char *name, const void *data,
			  size_t size, char *err, size_t len)
{
	struct report_file f;

	if (report_file_open(&f, dir, name, err, len) != 0)
		return -1;
	errno = 0;
	if (size > 0 && fwrite(data, 1, size, f.fp) != size) {
		int saved = errno ? errno : EIO;

		report_file_discard(&f);
		report_errf(err, len, "cannot write %s: %s", f.path,
			    strerror(saved));
		return -1;
	}
	return report_file_commit(&f, err, len);
}
