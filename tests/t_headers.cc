// tests/t_headers.cc -- every public header compiles as C++ and links.
#include "cont.h"
#include "hb.h"
#include "flq.h"
#include "td.h"
#include "iso.h"
#include "iso_frf.h"
#include "iso_branch.h"
#include "iso_attractors.h"
#include "iso_io.h"
#include "iso_map.h"
#include "iso_cont.h"
#include "iso_rubber.h"
#include "mount6.h"
#include "nsys.h"
#include "rubber_identify.h"
#include "opt.h"

#include <cstdio>

int
main ()
{
  cont_params p = cont_params_default ();
  int ok = p.ds > 0 && cont_strerror (CONT_EINVAL) != 0;
  std::printf ("%sok 1 - public headers compile as C++ and link\n",
               ok ? "" : "not ");
  std::printf ("1..1\n");
  return ok ? 0 : 1;
}
