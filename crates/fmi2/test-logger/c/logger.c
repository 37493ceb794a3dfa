/* A real fmi2CallbackLogger: formats the printf-style message, then hands the text to Rust. */
#include <stdarg.h>
#include <stdio.h>

void fmi2_test_logger_sink(void *env, const char *instance_name, int status, const char *category,
                           const char *text);

void fmi2_test_logger(void *env, const char *instance_name, int status, const char *category,
                      const char *message, ...) {
    char buf[8192];
    va_list args;
    va_start(args, message);
    vsnprintf(buf, sizeof buf, message, args);
    va_end(args);
    fmi2_test_logger_sink(env, instance_name, status, category, buf);
}
