/*
 * lsan_suppressions.c - built into sil_run only with KHEPERA_SANITIZE.
 *
 * OSMesaMakeCurrent() keeps a record of each framebuffer it has seen and
 * libOSMesa never frees it (about 100 bytes per camera rig, once; see
 * tests/sil/camera/osmesa.lsan.supp). LeakSanitizer would report that at
 * exit and turn every successful run's exit status into 1, so sil_run
 * carries the suppression itself: its exit status then means what the
 * README says, without the user setting LSAN_OPTIONS. Only allocations
 * made inside libOSMesa are suppressed, nothing of ours.
 */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_options(void);

const char *__lsan_default_suppressions(void)
{
	return "leak:libOSMesa.so\n";
}

/* Without this LeakSanitizer lists the suppressions it used after the
 * summary line, which is meant to be the last line printed. */
const char *__lsan_default_options(void)
{
	return "print_suppressions=0";
}
