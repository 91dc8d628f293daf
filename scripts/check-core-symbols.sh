#!/usr/bin/env bash
# Fails when a static archive references the heap, exception machinery, guarded statics or RTTI.
# Usage: check-core-symbols.sh NM ARCHIVE
set -euo pipefail
nm_tool=$1
archive=$2
[ -f "$archive" ] || { echo "check-core-symbols: $archive: no such archive" >&2; exit 2; }

forbidden='^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|operator new|operator delete|__cxa_allocate_exception|__cxa_free_exception|__cxa_throw|__cxa_rethrow|__cxa_begin_catch|__cxa_guard_acquire|__cxa_guard_release|__gxx_personality_v0|_Unwind_Resume|std::__throw_|typeinfo for|typeinfo name for|vtable for __cxxabiv1)'
# Undefined references, and defined typeinfo (RTTI emitted by the archive itself).
undefined=$("$nm_tool" -C -u "$archive" | sed -n 's/^ *U //p' | grep -E "$forbidden" | sort -u || true)
rtti=$("$nm_tool" -C --defined-only "$archive" | grep -E ' (typeinfo for|typeinfo name for) ' | sort -u || true)
if [ -n "$undefined$rtti" ]; then
  echo "check-core-symbols: $archive breaks the core's promises:" >&2
  if [ -n "$undefined" ]; then sed 's/^/  references /' <<<"$undefined" >&2; fi
  if [ -n "$rtti" ]; then sed 's/^/  defines /' <<<"$rtti" >&2; fi
  exit 1
fi
objects=$("$nm_tool" -A "$archive" 2>/dev/null | cut -d: -f2 | sort -u | wc -l)
echo "check-core-symbols: $archive: $objects objects, no heap, exception or RTTI symbols"
