/* isolators/io/json_pos.h -- internal (not installed): where a key path lies
 * in the text of a JSON document, for "FILE:LINE:COL: key PATH: message"
 * errors of the JSON readers (system files, mount files).
 *
 * Part of isocont (libiso).  jansson reports the position of syntax
 * errors only; for semantic errors ("must be > 0") the readers keep the
 * key path of the value they are reading (iso_json_push_key / _index /
 * _pop) and this small scanner finds that value in the (already
 * validated) text.  A path element that does not exist (a missing key)
 * resolves to the deepest enclosing value that does.  Keys are compared
 * with their raw text between the quotes (a key written with escapes is
 * not found: the enclosing object is reported instead).
 *
 * Lines and columns are 1-based; a column counts characters (UTF-8
 * continuation bytes are not counted), like jansson's.
 */
#ifndef ISO_JSON_POS_H
#define ISO_JSON_POS_H

#include <stdarg.h>
#include <stddef.h>

#include <jansson.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Deepest key path that is tracked (deeper pushes are counted but the
 * position then refers to the deepest tracked level). */
#define ISO_JSON_MAXDEPTH 16

/* One element of a key path: object member (key != NULL, borrowed: it
 * must outlive its time on the path) or array index. */
typedef struct
{
  const char *key;
  size_t index;
} iso_json_elem;

/* A reader's position: the text, its name for messages and the path of
 * the value being read. */
typedef struct
{
  const char *text;   /* the whole document (borrowed)                 */
  const char *source; /* file name for messages (borrowed, may be NULL) */
  iso_json_elem path[ISO_JSON_MAXDEPTH];
  size_t depth;       /* may exceed ISO_JSON_MAXDEPTH (not tracked)     */
  int quoted;         /* message style: 0 "key PATH" (system files),
                         1 "key 'PATH'" with keys as written (mount
                         files)                                        */
} iso_json_pos;

/* Starts an empty path over text (style 0). */
void iso_json_pos_init (iso_json_pos *c, const char *text,
                        const char *source);
void iso_json_push_key (iso_json_pos *c, const char *key);
void iso_json_push_index (iso_json_pos *c, size_t index);
void iso_json_pop (iso_json_pos *c); /* no-op at depth 0 */

/* Byte offset into text of the value at path[0..n-1] (of its key's
 * opening quote instead when at_key is set and the last element is an
 * object member); a missing element gives the position of the deepest
 * enclosing value that exists. */
size_t iso_json_locate (const char *text, const iso_json_elem *path,
                        size_t n, int at_key);

/* 1-based line and column of byte offset off of text. */
void iso_json_line_col (const char *text, size_t off, int *line, int *col);

/* Writes "SOURCE:LINE:COL: key PATH: MESSAGE" into err (size errlen; the
 * position of the current path, or of its last key when at_key;
 * "SOURCE:LINE:COL: MESSAGE" for the empty path).  In the quoted style
 * it writes "SOURCE:LINE:COL: key 'PATH': MESSAGE", the keys joined as
 * written and "(top level)" for the empty path.  A NULL err or errlen 0
 * writes nothing. */
void iso_json_vmessage (const iso_json_pos *c, int at_key, char *err,
                        size_t errlen, const char *fmt, va_list ap);

/* iso_json_vmessage with the arguments of fmt; returns ISO_EPARAM. */
#if defined(__GNUC__)
__attribute__ ((format (printf, 5, 6)))
#endif
int iso_json_fail (const iso_json_pos *c, int at_key, char *err,
                   size_t errlen, const char *fmt, ...);

/* printf-style message into err (size errlen; NULL or 0 writes
 * nothing). */
#if defined(__GNUC__)
__attribute__ ((format (printf, 3, 4)))
#endif
void iso_json_errf (char *err, size_t errlen, const char *fmt, ...);

/* Parses text (duplicate keys refused).  The new reference, or NULL with
 * "SOURCE:LINE:COL: JSON syntax error: ..." in err (source NULL:
 * "<json>"). */
json_t *iso_json_parse (const char *text, const char *source, char *err,
                        size_t errlen);

/* Reads the file path into a NUL-terminated buffer *text (free()) of
 * *len bytes (len may be NULL), bounded as iso_input_read (directories,
 * devices, NUL bytes and files over ISO_INPUT_MAX_BYTES refused).
 * CONT_OK, CONT_EINVAL ("PATH: cannot open: REASON", "PATH: is a
 * directory, not a file", ...) or CONT_ENOMEM, the message in err. */
int iso_json_slurp (const char *path, char **text, size_t *len, char *err,
                    size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* ISO_JSON_POS_H */
