#!/usr/bin/env python3
"""Image check of a linked bare-metal firmware image (cmake/AuvImageChecks.cmake).

Fails (exit 1) when the image
  * defines a heap or exception symbol: malloc, free, calloc, realloc, sbrk, operator
    new / delete, __cxa_throw, __cxa_allocate_exception, personality routines, _Unwind_*,
    or RTTI (typeinfo) objects;
  * holds unwinding tables: .ARM.exidx, .ARM.extab, .eh_frame, .gcc_except_table with
    content (the map file names the object that brought each in);
  * passes its flash or static RAM (.data + .bss) budget;
  * needs more stack than the linker script reserves: worst call path from the reset
    handler (frames of -fstack-usage, edges of -fcallgraph-info=su, library functions
    estimated from their disassembly) plus the worst interrupt handler plus the
    exception frame (Cortex-M4F with FPU state by default, --exception-frame-bytes); or has
    recursion, which has no bound;
  * with --forbid-soft-float (the fixed-point core on a Cortex-M3): links a soft-float
    helper of libgcc (__aeabi_f*, __aeabi_d*, __addsf3, __floatsisf, ...) or a float
    function of libm (sinf, sqrt, ...); the report names the functions that call them;
  * with --forbid-double (a node image on the Cortex-M4F, whose FPU is single precision):
    links a double-precision helper of libgcc (__aeabi_dadd, __aeabi_f2d, __muldf3, ...,
    and the float to 64-bit integer conversions, which libgcc computes in double) or a
    double function of libm (sin, sqrt, ...); the report names the callers too;
  * with --forbid-symbol REGEX (repeatable): defines a symbol whose demangled name matches
    (the flight image: the message table's descriptions, which only the host's tools read);
  * with --forbid-text TEXT (repeatable): holds TEXT in its loaded bytes (a description's
    text, which the compiler may place without a symbol of its own).
Prints the size report and, with --report, writes it to a file.
"""

import argparse
import collections
import glob
import os
import re
import subprocess
import sys

# (pattern on the mangled name, what it means)
FORBIDDEN_SYMBOLS = [
    (r"^_?(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|valloc|pvalloc)$",
     "heap allocation"),
    (r"^_(malloc|free|calloc|realloc|memalign)_r$", "heap allocation (newlib reentrant)"),
    (r"^_?sbrk(_r)?$", "heap growth (sbrk)"),
    (r"^_Zn[wa]", "operator new"),
    (r"^_Zd[la]", "operator delete"),
    (r"^__cxa_(throw|allocate_exception|free_exception|begin_catch|end_catch|rethrow|"
     r"end_cleanup|call_unexpected|get_exception_ptr)$", "C++ exception machinery"),
    (r"^__gxx_personality_", "C++ exception personality routine"),
    (r"^__aeabi_unwind_cpp_pr[0-9]$", "ARM EHABI personality routine"),
    (r"^_Unwind_", "stack unwinder"),
    (r"^__gcc_personality_", "C exception personality routine"),
    (r"^_ZTI", "RTTI (typeinfo)"),
]

# Floating point done in software: libgcc's helpers (the ARM EABI names and the generic
# ones) and libm's functions on float or double. A core that computes in fixed point links
# none of them.
SOFT_FLOAT_SYMBOLS = [
    (r"^__aeabi_(f|d)(add|sub|rsub|mul|div|neg|cmp|cmpeq|cmplt|cmple|cmpge|cmpgt|cmpun)$",
     "soft-float arithmetic (EABI)"),
    (r"^__aeabi_c(f|d)(cmpeq|cmple|rcmple)$", "soft-float comparison (EABI)"),
    (r"^__aeabi_(f2d|d2f|f2h|d2h|h2f|f2iz|f2uiz|d2iz|d2uiz|f2lz|f2ulz|d2lz|d2ulz)$",
     "soft-float conversion (EABI)"),
    (r"^__aeabi_(i2f|ui2f|l2f|ul2f|i2d|ui2d|l2d|ul2d)$", "integer to float conversion (EABI)"),
    (r"^__(add|sub|mul|div|neg)(s|d|t)f3$", "soft-float arithmetic"),
    (r"^__(eq|ne|lt|le|gt|ge|unord|cmp)(s|d)f2$", "soft-float comparison"),
    (r"^__(extendsfdf2|truncdfsf2|fix(uns)?(s|d)f(s|d|t)i|float(un)?(s|d|t)i(s|d)f)$",
     "soft-float conversion"),
    (r"^__(powi|mul|div)(s|d)(f2|c3)$", "soft-float library routine"),
    (r"^(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|"
     r"log1p|pow|sqrt|cbrt|hypot|fmod|remainder|floor|ceil|round|lround|trunc|frexp|ldexp|"
     r"modf|fabs|copysign|nearbyint|rint|__ieee754_\w+)f?$", "floating-point libm function"),
]

# Double precision done in software (the M4F's FPU has single-precision instructions
# only): what a node image must not link (issue 12).
DOUBLE_SYMBOLS = [
    (r"^__aeabi_d(add|sub|rsub|mul|div|neg|cmp|cmpeq|cmplt|cmple|cmpge|cmpgt|cmpun)$",
     "double arithmetic (EABI)"),
    (r"^__aeabi_cd(cmpeq|cmple|rcmple)$", "double comparison (EABI)"),
    (r"^__aeabi_(f2d|d2f|d2h|d2iz|d2uiz|d2lz|d2ulz|i2d|ui2d|l2d|ul2d)$",
     "double conversion (EABI)"),
    (r"^__aeabi_(f2lz|f2ulz)$", "float to 64-bit integer (libgcc computes it in double)"),
    (r"^__(add|sub|mul|div|neg)df3$", "double arithmetic"),
    (r"^__(eq|ne|lt|le|gt|ge|unord|cmp)df2$", "double comparison"),
    (r"^__(extendsfdf2|truncdfsf2|fix(uns)?df(s|d|t)i|float(un)?(s|d|t)idf)$",
     "double conversion"),
    (r"^(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|"
     r"log1p|pow|sqrt|cbrt|hypot|fmod|remainder|remquo|floor|ceil|round|lround|llround|"
     r"trunc|frexp|ldexp|scalbn|scalbln|ilogb|logb|modf|fabs|copysign|nearbyint|rint|lrint|"
     r"llrint|nextafter|fmin|fmax|fma|fdim|erf|erfc|lgamma|tgamma|asinh|acosh|atanh|sincos|"
     r"__fpclassifyd)$", "double libm function"),
    (r"^__(ieee754|kernel)_(?!\w*f(_r)?$)\w+$", "double libm kernel"),
    (r"^__(powi|mul|div)d(f2|c3)$", "double library routine"),
]

UNWIND_SECTIONS = (".ARM.exidx", ".ARM.extab", ".eh_frame", ".eh_frame_hdr",
                   ".gcc_except_table")

# Cortex-M4F exception entry with a live FPU context: 8 core + 18 FP words [bytes].
EXCEPTION_FRAME_BYTES = 104


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def loaded_bytes(objdump, image):
    """The contents of the image's loaded sections (objdump -s, hex dump read back)."""
    out = bytearray()
    keep = False
    for line in run([objdump, "-s", image]).splitlines():
        if line.startswith("Contents of section"):
            keep = not any(s in line for s in (".debug", ".comment", ".ARM.attributes", ".symtab"))
            continue
        m = re.match(r"^ [0-9a-f]+ ((?:[0-9a-f]{2,8} ){1,4})", line)
        if m and keep:
            out += bytes.fromhex(m.group(1).replace(" ", ""))
    return bytes(out)


def symbols(nm, image):
    """Defined symbols: list of (mangled, demangled)."""
    plain = run([nm, "--defined-only", image]).splitlines()
    demangled = run([nm, "--defined-only", "-C", image]).splitlines()
    out = []
    for a, b in zip(plain, demangled):
        pa, pb = a.split(None, 2), b.split(None, 2)
        if len(pa) == 3:
            out.append((pa[2], pb[2] if len(pb) == 3 else pa[2]))
    return out


# Flash pages the node stores into (the freshness log, the rotated key): NOLOAD sections
# in flash (firmware/app/baremetal/mps2.ld).
STORE_SECTIONS = (".auv_freshness", ".auv_rotated_key")


def sections(readelf, image):
    """Allocated sections: name -> (type, size, flags, address, file offset)."""
    out = {}
    for line in run([readelf, "-S", "-W", image]).splitlines():
        m = re.match(r"\s*\[\s*\d+\]\s+(\S+)\s+(\S+)\s+([0-9a-f]+)\s+([0-9a-f]+)\s+([0-9a-f]+)\s+"
                     r"[0-9a-f]+\s+(\S*)\s+\d+\s+\d+\s+\d+", line)
        if m:
            name, kind, flags = m.group(1), m.group(2), m.group(6)
            if "A" in flags:
                out[name] = (kind, int(m.group(5), 16), flags, int(m.group(3), 16),
                             int(m.group(4), 16))
    return out


def virtual_functions(nm, image, secs):
    """Functions that virtual calls can reach: every entry of every vtable (_ZTV) in the
    image. An indirect call is taken to reach the deepest of them (sound for virtual
    dispatch; other function pointers stay "not followed")."""
    functions = {}
    for line in run([nm, "--defined-only", image]).splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] in "TtW":
            functions[int(parts[0], 16)] = parts[2]
    blob = open(image, "rb").read()
    found = set()
    for line in run([nm, "--defined-only", "-S", image]).splitlines():
        parts = line.split()
        if len(parts) != 4 or not parts[3].startswith("_ZTV"):
            continue
        addr, size = int(parts[0], 16), int(parts[1], 16)
        for kind, sec_size, _, base, offset in secs.values():
            if kind != "NOBITS" and base <= addr < base + sec_size:
                at = offset + (addr - base)
                for i in range(0, size, 4):
                    word = int.from_bytes(blob[at + i:at + i + 4], "little") & ~1
                    name = functions.get(word)
                    if name and name != "__cxa_pure_virtual":
                        found.add(name)
                break
    return found


def map_contributors(map_file, section):
    """Input files that put content into an output section, from the linker map."""
    if not os.path.exists(map_file):
        return []
    found, inside = [], False
    for line in open(map_file, encoding="utf-8", errors="replace"):
        if re.match(r"^\S", line):
            inside = line.split()[0] == section
            continue
        if inside:
            m = re.match(r"^\s+\S*\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S.*)$", line)
            if m and int(m.group(1), 16) > 0:
                found.append(m.group(2).strip())
    return found


# ---- stack -------------------------------------------------------------------------------

def plain_name(title):
    # Functions with internal linkage are titled "<file>:<mangled>" in the .ci files.
    return title.rsplit(":", 1)[-1] if ":" in title and not title.startswith("_") else title


def read_callgraphs(dirs):
    frames, edges = {}, collections.defaultdict(set)
    node_re = re.compile(r'node: \{ title: "([^"]+)" label: "((?:[^"\\]|\\.)*)"')
    edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for d in dirs:
        for path in glob.glob(os.path.join(d, "**", "*.ci"), recursive=True):
            for line in open(path, encoding="utf-8", errors="replace"):
                m = node_re.search(line)
                if m:
                    size = re.search(r"(\d+) bytes \((\w[\w,]*)\)", m.group(2))
                    if size:
                        name = plain_name(m.group(1))
                        if "dynamic" in size.group(2) and "bounded" not in size.group(2):
                            frames[name] = max(frames.get(name, 0), int(size.group(1)))
                            edges[name].add("__dynamic_stack")
                        else:
                            frames[name] = max(frames.get(name, 0), int(size.group(1)))
                    continue
                m = edge_re.search(line)
                if m:
                    edges[plain_name(m.group(1))].add(plain_name(m.group(2)))
    return frames, edges


def disassembly_graph(objdump, image):
    """Frame estimate (every sp decrement) and direct callees of each function."""
    frames, edges = {}, collections.defaultdict(set)
    current = None
    func_re = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")
    for line in run([objdump, "-d", "--no-show-raw-insn", image]).splitlines():
        m = func_re.match(line)
        if m:
            current = m.group(1)
            frames.setdefault(current, 0)
            continue
        if current is None or "\t" not in line:
            continue
        parts = line.split("\t")
        if len(parts) < 2:
            continue
        op = parts[1].strip()
        args = parts[2].strip() if len(parts) > 2 else ""
        if op in ("push", "push.w") or (op.startswith("stmdb") and args.startswith("sp!")):
            frames[current] += 4 * count_registers(args)
        elif op == "vpush" or (op.startswith("vstmdb") and args.startswith("sp!")):
            frames[current] += register_bytes(args)
        elif op in ("sub", "sub.w", "subw") and re.match(r"sp,\s*(sp,\s*)?#", args):
            frames[current] += int(re.search(r"#(\d+)", args).group(1))
        elif op.startswith("str") and re.search(r"\[sp, #-(\d+)\]!", args):
            frames[current] += int(re.search(r"\[sp, #-(\d+)\]!", args).group(1))
        elif op in ("bl", "blx", "b", "b.w", "b.n") or re.match(r"^b(eq|ne|cs|cc|mi|pl|hi|ls|ge|lt|gt|le)\.w$", op):
            target = re.search(r"<([^>+]+)>", args)
            if target and target.group(1) != current:
                edges[current].add(target.group(1))
            elif op == "blx" and not target:
                edges[current].add("__indirect_call")
    return frames, edges


def count_registers(text):
    text = text[text.find("{") + 1:text.find("}")]
    n = 0
    for item in text.split(","):
        item = item.strip()
        m = re.match(r"r(\d+)-r(\d+)", item)
        n += int(m.group(2)) - int(m.group(1)) + 1 if m else 1
    return n


def register_bytes(text):
    text = text[text.find("{") + 1:text.find("}")]
    total = 0
    for item in text.split(","):
        item = item.strip()
        m = re.match(r"([sd])(\d+)(?:-[sd](\d+))?", item)
        if m:
            count = int(m.group(3)) - int(m.group(2)) + 1 if m.group(3) else 1
            total += count * (4 if m.group(1) == "s" else 8)
    return total


class StackAnalysis:
    def __init__(self, ci_frames, ci_edges, dis_frames, dis_edges, defined, virtuals):
        self.virtuals = sorted(v for v in virtuals)
        self.frames, self.source = {}, {}
        for name in defined:
            if name in ci_frames:
                self.frames[name], self.source[name] = ci_frames[name], "su"
            elif name in dis_frames:
                self.frames[name], self.source[name] = dis_frames[name], "disasm"
        self.edges = collections.defaultdict(set)
        for graph in (ci_edges, dis_edges):
            for a, targets in graph.items():
                if a in self.frames:
                    self.edges[a] |= {t for t in targets if t in self.frames or t.startswith("__")}
        self.constructors = sorted(n for n in self.frames if n.startswith("_GLOBAL__sub_I_"))
        self.memo, self.cycles, self.indirect = {}, [], set()

    def worst(self, name):
        """(bytes, path) of the deepest call chain from name."""
        return self._worst(name, (), (), False)[:2]

    def _worst(self, name, stack, virtual_edges, via_virtual):
        # Returns (bytes, path, pruned). stack: the chain above; virtual_edges[i]: whether
        # the call into stack[i] was a virtual one. A virtual call is taken to reach every
        # vtable entry (the image's implementations of every interface): sound, but it
        # closes cycles that the types rule out (a bus send reaching the actuator output's
        # write), so a cycle through a virtual call is cut, not reported; a result that
        # needed such a cut depends on the chain and is not memoised. A cycle of direct
        # calls is recursion and is reported.
        if name in self.memo:
            return self.memo[name]
        if name in stack:
            at = stack.index(name)
            if via_virtual or any(virtual_edges[at + 1:]):
                return (0, (), True)
            self.cycles.append(stack[at:] + (name,))
            return (0, (name,), False)
        chain, edges = stack + (name,), virtual_edges + (via_virtual,)
        best, pruned = (0, ()), False
        for callee in sorted(self.edges.get(name, ())):
            if callee == "__dynamic_stack":
                self.indirect.add(name + " (dynamic stack)")
                continue
            if callee == "__indirect_call":
                if name == "auv_reset_handler":
                    targets, virtual = self.constructors, False
                elif self.virtuals:
                    targets, virtual = self.virtuals, True
                else:
                    self.indirect.add(name)
                    targets, virtual = [], False
            else:
                targets, virtual = [callee], False
            for target in targets:
                sub = self._worst(target, chain, edges, virtual)
                pruned = pruned or sub[2]
                best = max(best, sub[:2])
        result = (self.frames.get(name, 0) + best[0], (name,) + best[1], pruned)
        if not pruned:
            self.memo[name] = result
        return result


# ---- report ------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--image", required=True)
    ap.add_argument("--nm", required=True)
    ap.add_argument("--readelf", required=True)
    ap.add_argument("--objdump", required=True)
    ap.add_argument("--flash-budget", type=int, required=True)
    ap.add_argument("--ram-budget", type=int, required=True)
    ap.add_argument("--stack-budget", type=int, required=True)
    ap.add_argument("--callgraph-dir", action="append", default=[])
    ap.add_argument("--forbid-soft-float", action="store_true",
                    help="fail when a soft-float helper or a float libm function is linked")
    ap.add_argument("--forbid-double", action="store_true",
                    help="fail when a double-precision helper or a double libm function is "
                         "linked")
    ap.add_argument("--forbid-symbol", action="append", default=[], metavar="REGEX",
                    help="fail when a symbol whose demangled name matches REGEX is defined")
    ap.add_argument("--forbid-text", action="append", default=[], metavar="TEXT",
                    help="fail when the image's loaded bytes hold TEXT")
    ap.add_argument("--exception-frame-bytes", type=int, default=EXCEPTION_FRAME_BYTES,
                    help="stack of one exception entry (104: Cortex-M4F with FPU state; "
                         "32: Cortex-M3)")
    ap.add_argument("--report")
    a = ap.parse_args()

    failures, lines = [], []
    name = os.path.basename(a.image)
    lines.append(f"Image check: {name}")

    syms = symbols(a.nm, a.image)
    READABLE.update(dict(syms))
    bad = []
    for mangled, readable in syms:
        for pattern, why in FORBIDDEN_SYMBOLS:
            if re.search(pattern, mangled):
                bad.append(f"{readable} ({why})")
    if bad:
        failures.append("forbidden symbols linked: " + "; ".join(sorted(set(bad))))
    if a.forbid_text:
        loaded = loaded_bytes(a.objdump, a.image)
        for text in a.forbid_text:
            found = text.encode() in loaded
            if found:
                failures.append(f"text this image must not hold: '{text}'")
            lines.append(f"  text '{text}': " + ("FOUND" if found else "none"))
    for rule in a.forbid_symbol:
        matched = sorted({readable for _, readable in syms if re.search(rule, readable)})
        if matched:
            failures.append(f"symbols this image must not define ({rule}): " + "; ".join(matched))
        lines.append(f"  symbols matching {rule}: " + (f"FOUND ({len(matched)})" if matched else "none"))
    lines.append("  forbidden symbols (heap, exceptions, RTTI): " + ("FOUND" if bad else "none"))
    soft_float = sorted({m for m, _ in syms
                         for pattern, _ in SOFT_FLOAT_SYMBOLS if re.search(pattern, m)})
    doubles = sorted({m for m, _ in syms
                      for pattern, _ in DOUBLE_SYMBOLS if re.search(pattern, m)})

    secs = sections(a.readelf, a.image)
    map_file = os.path.splitext(a.image)[0] + ".map"
    unwind = [(s, secs[s][1]) for s in UNWIND_SECTIONS if s in secs and secs[s][1] > 0]
    for s, size in unwind:
        who = map_contributors(map_file, s)
        failures.append(f"unwinding table {s} ({size} B) from: " + (", ".join(who) or "?"))
    lines.append("  unwinding tables: " + (", ".join(f"{s} {n} B" for s, n in unwind) or "none"))

    # The store pages are flash the image reserves but does not write (NOLOAD, mps2.ld: an
    # update keeps what the node stored): flash, not RAM.
    flash = {s: v[1] for s, v in secs.items() if v[0] != "NOBITS" or s in STORE_SECTIONS}
    # .data (in RAM, its initial values in flash) and everything zero-initialised.
    ram = {s: v[1] for s, v in secs.items()
           if s != ".stack" and s not in STORE_SECTIONS
           and (v[0] == "NOBITS" or (s.startswith(".data") and "W" in v[2]))}
    stack_reserved = secs.get(".stack", ("", 0, ""))[1]
    flash_total, ram_total = sum(flash.values()), sum(ram.values())

    def pct(x, of):
        return f"{100.0 * x / of:.1f} %" if of else "-"

    def detail(parts):
        return ", ".join(f"{s} {n}" for s, n in sorted(parts.items(), key=lambda kv: -kv[1]) if n)

    lines.append(f"  flash:      {flash_total:7d} B of {a.flash_budget:7d} B budget "
                 f"({pct(flash_total, a.flash_budget)})   [{detail(flash)}]")
    lines.append(f"  static RAM: {ram_total:7d} B of {a.ram_budget:7d} B budget "
                 f"({pct(ram_total, a.ram_budget)})   [{detail(ram)}]")
    if flash_total > a.flash_budget:
        failures.append(f"flash {flash_total} B exceeds the budget of {a.flash_budget} B")
    if ram_total > a.ram_budget:
        failures.append(f"static RAM {ram_total} B exceeds the budget of {a.ram_budget} B")

    # Largest RAM objects: where a RAM overrun would be fixed.
    sized = run([a.nm, "--defined-only", "-C", "-S", "--size-sort", a.image]).splitlines()
    ram_objects = [l.split(None, 3) for l in sized if len(l.split(None, 3)) == 4
                   and l.split(None, 3)[2] in "bBdD"]
    top = ram_objects[-4:][::-1]
    if top:
        lines.append("  largest RAM objects: " +
                     "; ".join(f"{o[3]} {int(o[1], 16)} B" for o in top))

    ci_frames, ci_edges = read_callgraphs(a.callgraph_dir)
    dis_frames, dis_edges = disassembly_graph(a.objdump, a.image)
    def forbid(helpers, what, summary):
        # Who calls them: the place in the code to fix (helpers calling helpers left out).
        callers = collections.defaultdict(set)
        for caller, callees in dis_edges.items():
            if caller not in helpers:
                for callee in callees & set(helpers):
                    callers[callee].add(demangle_short(caller))
        if helpers:
            described = []
            for helper in helpers:
                # Our functions first (the place to fix), library internals after.
                who = sorted(callers.get(helper, ()), key=lambda n: (n.startswith("_"), n))
                shown = ", ".join(who[:3]) + (f" and {len(who) - 3} more" if len(who) > 3 else "")
                described.append(f"{helper}" + (f" (called from {shown})" if who else ""))
            failures.append(f"{what} linked ({len(helpers)}): " + "; ".join(described))
        lines.append(f"  {summary}: " + (f"FOUND ({len(helpers)})" if helpers else "none"))

    if a.forbid_soft_float:
        forbid(soft_float, "soft-float helpers", "soft-float helpers and float libm functions")
    if a.forbid_double:
        forbid(doubles, "double-precision helpers", "double-precision helpers and libm functions")
    defined = {m for m, _ in syms}
    virtuals = virtual_functions(a.nm, a.image, secs)
    analysis = StackAnalysis(ci_frames, ci_edges, dis_frames, dis_edges, defined, virtuals)
    main_bytes, main_path = analysis.worst("auv_reset_handler")
    handlers = sorted(n for n in analysis.frames
                      if re.match(r"^auv_\w+_handler$", n) and n != "auv_reset_handler")
    isr = max((analysis.worst(h) for h in handlers), default=(0, ()))
    total = main_bytes + isr[0] + a.exception_frame_bytes
    biggest_frame = max(((f, n) for n, f in analysis.frames.items() if analysis.source[n] == "su"),
                        default=(0, "-"))
    estimated = sorted({n for n in main_path + isr[1] if analysis.source.get(n) == "disasm"})
    lines.append(f"  stack:      {total:7d} B of {stack_reserved:7d} B reserved "
                 f"({pct(total, stack_reserved)}) = main path {main_bytes} B + interrupt "
                 f"{isr[0]} B + exception frame {a.exception_frame_bytes} B")
    lines.append(f"  call depth: {len(main_path)} (worst path: " +
                 " -> ".join(demangle_short(n) for n in main_path) + ")")
    lines.append(f"  largest frame (-fstack-usage): {biggest_frame[0]} B in "
                 f"{demangle_short(biggest_frame[1])}")
    if estimated:
        lines.append("  frames estimated from disassembly (library code): " +
                     ", ".join(estimated))
    if virtuals:
        lines.append(f"  virtual calls: taken to reach any of the {len(virtuals)} vtable entries "
                     "(" + ", ".join(demangle_short(v) for v in sorted(virtuals)) + ")")
    if analysis.indirect:
        lines.append("  indirect calls not followed: " +
                     ", ".join(demangle_short(n) for n in sorted(analysis.indirect)))
    if analysis.cycles:
        failures.append("recursion (stack has no bound): " +
                        "; ".join(" -> ".join(c) for c in analysis.cycles))
    if stack_reserved != a.stack_budget:
        failures.append(f"the linker script reserves {stack_reserved} B of stack, the budget "
                        f"says {a.stack_budget} B")
    if total > stack_reserved:
        failures.append(f"worst-case stack {total} B exceeds the {stack_reserved} B reserved")

    lines.append("  result: " + ("FAILED" if failures else "ok"))
    for f in failures:
        lines.append("  error: " + f)
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.report:
        with open(a.report, "w", encoding="utf-8") as out:
            out.write(text)
    return 1 if failures else 0


READABLE = {}


def demangle_short(name):
    """The demangled name without its parameter list (nm -C gave the names)."""
    text = READABLE.get(name, name)
    depth, out = 0, []
    for ch in text:
        if ch == "(" and depth == 0 and out and not "".join(out).endswith("operator"):
            break
        depth += ch == "<"
        depth -= ch == ">"
        out.append(ch)
    return "".join(out).replace("(anonymous namespace)::", "").replace("auv::", "")


if __name__ == "__main__":
    sys.exit(main())
