/* A printf-style fmi2CallbackLogger for the tests: the format and its variadic arguments are
 * expanded with vsnprintf and the text is handed to the Rust side (lib.rs), together with the
 * format itself, so that a test can check both. Built for the tests only, never into the FMU. */

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

/* In lib.rs. `text` is NULL when the message could not be formatted. */
extern void particle_drag_test_support_record(void *environment, const char *instance, unsigned int status,
                                              const char *category, const char *format, const char *text);

/* fmi2CallbackLogger (fmi2Status is an enum of small non-negative values: passed as unsigned int). */
void particle_drag_test_support_logger(void *environment, const char *instance, unsigned int status,
                                       const char *category, const char *format, ...) {
    char small[1024];
    char *text = NULL;
    if (format != NULL) {
        va_list args;
        va_start(args, format);
        int n = vsnprintf(small, sizeof small, format, args);
        va_end(args);
        if (n >= 0 && (size_t)n < sizeof small) {
            text = small;
        } else if (n >= 0) {
            text = malloc((size_t)n + 1);
            if (text != NULL) {
                va_start(args, format);
                vsnprintf(text, (size_t)n + 1, format, args);
                va_end(args);
            }
        }
    }
    particle_drag_test_support_record(environment, instance, status, category, format, text);
    if (text != NULL && text != small) {
        free(text);
    }
}
