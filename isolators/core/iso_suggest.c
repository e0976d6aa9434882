/* isolators/core/iso_suggest.c -- "did you mean ...": the known name
 * nearest to a misspelt one by edit distance.
 *
 * Part of isocont.  The distance is the Levenshtein distance (insertions,
 * deletions and substitutions of one character each cost 1) with the
 * letters compared without case, so "zhat" finds "Zhat". */
#include <ctype.h>
#include <string.h>
#include "iso.h"

/* Longest name compared (longer ones are never suggested). */
#define ISO_SUGGEST_MAXLEN 64

/* Levenshtein distance of a and b without case (both shorter than
 * ISO_SUGGEST_MAXLEN), by the two-row recurrence
 * d(i, j) = min (d(i-1, j) + 1, d(i, j-1) + 1, d(i-1, j-1) + [a_i != b_j]). */
static size_t
edit_distance (const char *a, size_t la, const char *b, size_t lb)
{
  size_t row[2][ISO_SUGGEST_MAXLEN + 1], i, j;
  for (j = 0; j <= lb; j++)
    row[0][j] = j;
  for (i = 1; i <= la; i++)
    {
      size_t *cur = row[i & 1], *prev = row[(i - 1) & 1];
      cur[0] = i;
      for (j = 1; j <= lb; j++)
        {
          size_t sub = prev[j - 1]
                       + (tolower ((unsigned char) a[i - 1])
                          != tolower ((unsigned char) b[j - 1]));
          size_t del = prev[j] + 1, ins = cur[j - 1] + 1;
          cur[j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
        }
    }
  return row[la & 1][lb];
}

const char *
iso_suggest (const char *word, const char *const cand[], size_t n)
{
  size_t lw, i, best = (size_t) -1, limit;
  const char *pick = NULL;
  if (word == NULL || cand == NULL || (lw = strlen (word)) == 0
      || lw >= ISO_SUGGEST_MAXLEN)
    return NULL;
  /* a typo is at most about one edit in three characters */
  limit = lw <= 4 ? 1 : lw <= 8 ? 2 : 3;
  for (i = 0; i < n; i++)
    {
      size_t lc, d;
      if (cand[i] == NULL || (lc = strlen (cand[i])) >= ISO_SUGGEST_MAXLEN
          || strcmp (cand[i], word) == 0)
        continue;
      d = edit_distance (word, lw, cand[i], lc);
      if (d <= limit && d < lc && (best == (size_t) -1 || d < best))
        {
          best = d;
          pick = cand[i];
        }
    }
  return pick;
}
