#!/usr/bin/env bash
# Regenerates the firmware numbers table (instructions per control call per
# law and phase, stack high-water mark, flash and RAM of the controller) into
# firmware/qemu-m4f/README.md and prints it. Checks the budgets (exit 1 if
# one is missed).
#
#   ./scripts/firmware-report.sh           full report (M4F + M0, sizes; writes the README)
#   ./scripts/firmware-report.sh --quick   M4F instructions and stack only, no README
#
# Laws: the explicit call of each controller, and the implicit one
# (`ptc_core::discrete::ImplicitController`) of the three paper controllers,
# with its ratio to the explicit call at the same state.
#
# Instructions: QEMU's `-singlestep -d exec,nochain` trace (one line per
# executed instruction) of the `bench` binary; counted are the lines between
# the markers `ptc_mark_start` / `ptc_mark_end` that lie in the called
# function and its callees (the caller's argument set-up is not counted).
# Stack: painting 2 KiB below the caller's SP, calling, scanning.
# Along the loops: the `loops` binary measures every sample of the implicit
# loops (and the explicit call at the same states) with SysTick under QEMU's
# -icount; the worst implicit sample per law is checked against a budget.
# Flash/RAM: llvm-size of the `size` binary with the law, with the law
# constructed but not called, and with neither.
set -euo pipefail
cd "$(dirname "$0")/.."
source firmware/qemu-m4f/setup.sh
quick=0
[ "${1:-}" = "--quick" ] && quick=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

laws=(linear3 linear2 basin3 aldana2 linear3-implicit basin3-implicit aldana2-implicit)
phases=(early nearTc after)
ncalls=$((${#laws[@]} * ${#phases[@]}))

# bench TARGET QEMU... : writes $tmp/TARGET.counts (one count per call, in
# order: the explicit calls, then the implicit ones) and $tmp/TARGET.out (the
# BENCH lines with the stack).
bench() {
    local target=$1
    shift
    : >"$tmp/$target.counts"
    : >"$tmp/$target.out"
    : >"$tmp/$target.empty.all"
    local features n
    for features in "" bench-implicit; do
        (cd "$FW" && cargo build -q --release --locked --target "$target" --bin bench --features "$features")
        timeout 600 "$@" "$FW_TARGET/$target/release/bench" -singlestep -d exec,nochain \
            >>"$tmp/$target.out" 2>"$tmp/$target.trace"
        awk '$NF=="ptc_mark_start"{on=1;n=0;next}
             $NF=="ptc_mark_end"{if(on)print n; on=0; next}
             on && $NF !~ /cortex_m_rt_main/ {n++}' "$tmp/$target.trace" >"$tmp/$target.all"
        # Odd lines: the empty call of the same shape; even lines: the control call.
        awk 'NR%2==0' "$tmp/$target.all" >>"$tmp/$target.counts"
        awk 'NR%2==1' "$tmp/$target.all" >>"$tmp/$target.empty.all"
        rm -f "$tmp/$target.trace"
    done
    sort -u "$tmp/$target.empty.all" >"$tmp/$target.empty"
    n=$(wc -l <"$tmp/$target.counts")
    [ "$n" = "$ncalls" ] || { echo "bench $target: expected $ncalls counts, got $n"; cat "$tmp/$target.out"; exit 1; }
}

bench thumbv7em-none-eabihf qemu-system-arm -machine mps2-an386 -cpu cortex-m4 \
    -semihosting-config enable=on,target=native -nographic -kernel
if [ $quick = 0 ]; then
    bench thumbv6m-none-eabi qemu-system-arm -machine microbit \
        -semihosting-config enable=on,target=native -nographic -kernel
fi

# The loops binary (M4F): SysTick under -icount shift=10 counts 25.6 ticks an
# instruction (src/bin/loops.rs); its LOOP lines go to $tmp/loops.out.
(cd "$FW" && cargo build -q --release --locked --target thumbv7em-none-eabihf --bin loops)
timeout 600 "${QEMU_M4F[@]}" "$FW_TARGET/thumbv7em-none-eabihf/release/loops" -icount shift=10,sleep=off >"$tmp/loops.out"
if [ $quick = 0 ]; then
    # The same on the M0 (16 MHz: 16.384 ticks an instruction).
    (cd "$FW" && cargo build -q --release --locked --target thumbv6m-none-eabi --bin loops)
    timeout 600 "${QEMU_M0[@]}" "$FW_TARGET/thumbv6m-none-eabi/release/loops" -icount shift=10,sleep=off >"$tmp/loops-m0.out"
fi

count() { sed -n "$(($2 + 1))p" "$tmp/$1.counts"; }
# loop_table FILE: the LOOP lines of the loops binary as a table.
loop_table() {
    echo "| law | phase | samples | implicit max | implicit mean | explicit max | explicit mean | samples with implicit > 2x explicit |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|"
    awk '$1=="LOOP" {
            for (i = 4; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
            printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $2, $3, v["samples"], v["implicit_max"], v["implicit_mean"], v["explicit_max"], v["explicit_mean"], v["over_2x"]
         }' "$1"
}
stack() { awk -v l="$2" -v p="$3" '$1=="BENCH" && $2==l && $3==p { sub("stack=","",$6); print $6 }' "$tmp/$1.out"; }

# idx LAW PHASE: the call's line in the counts (0-based).
idx() {
    local i=0 l p
    for l in "${laws[@]}"; do
        for p in "${phases[@]}"; do
            [ "$l" = "$1" ] && [ "$p" = "$2" ] && { echo $i; return; }
            i=$((i + 1))
        done
    done
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1fx", a / b }'; }

fail=0
budget() { # name value limit
    if [ "$2" -ge "$3" ]; then
        echo "BUDGET MISSED: $1 = $2 (budget < $3)"
        fail=1
    fi
}

{
    echo "| law | phase | t | M4F instructions/call | M4F stack (B) | M0 instructions/call | M0 stack (B) |"
    echo "|---|---|---|---:|---:|---:|---:|"
    i=0
    for l in "${laws[@]}"; do
        for p in "${phases[@]}"; do
            t=$(awk -v l="$l" -v p="$p" '$1=="BENCH" && $2==l && $3==p { sub("t=","",$4); print $4 }' "$tmp/thumbv7em-none-eabihf.out")
            c4=$(count thumbv7em-none-eabihf $i)
            s4=$(stack thumbv7em-none-eabihf "$l" "$p")
            if [ $quick = 0 ]; then
                c0=$(count thumbv6m-none-eabi $i)
                s0=$(stack thumbv6m-none-eabi "$l" "$p")
            else
                c0="–"
                s0="–"
            fi
            echo "| $l | $p | $t | $c4 | $s4 | $c0 | $s0 |"
            case $l in
                linear3) budget "$l $p M4F instructions" "$c4" 300 ;;
                aldana2) budget "$l $p M4F instructions" "$c4" 1500 ;;
                basin3) budget "$l $p M4F instructions" "$c4" 800 ;;
                *-implicit) ;; # reported against the explicit call below, no budget
            esac
            budget "$l $p M4F stack" "$s4" 512
            i=$((i + 1))
        done
    done
    echo
    echo "The implicit call (\`ImplicitController::control\`, default horizon and tolerance) against the explicit one at the same state (goal: <= 2x on the M4F):"
    echo
    echo "| law | phase | M4F implicit/explicit | M0 implicit/explicit |"
    echo "|---|---|---:|---:|"
    for l in linear3 basin3 aldana2; do
        for p in "${phases[@]}"; do
            ie=$(idx "$l" "$p")
            ii=$(idx "$l-implicit" "$p")
            r4=$(ratio "$(count thumbv7em-none-eabihf "$ii")" "$(count thumbv7em-none-eabihf "$ie")")
            if [ $quick = 0 ]; then
                r0=$(ratio "$(count thumbv6m-none-eabi "$ii")" "$(count thumbv6m-none-eabi "$ie")")
            else
                r0="–"
            fi
            echo "| $l | $p | $r4 | $r0 |"
        done
    done
    echo
    echo "Empty call of the same shape (the measuring frame): M4F $(paste -sd/ "$tmp/thumbv7em-none-eabihf.empty") instructions$([ $quick = 0 ] && echo ", M0 $(paste -sd/ "$tmp/thumbv6m-none-eabi.empty")")."
    echo
    echo "Along the implicit loops (the \`loops\` binary: every sample of the firmware check's implicit loop from each paper initial state, Ex:Polyakov with its disturbance, \`h = 1e-3\`; the explicit call measured at the same states; M4F instructions per call):"
    echo
    loop_table "$tmp/loops.out"
    if [ $quick = 0 ]; then
        echo
        echo "The same on the M0 (soft float):"
        echo
        loop_table "$tmp/loops-m0.out"
    fi
} >"$tmp/table.md"
while read -r law max; do
    case $law in
        linear3) budget "$law loop implicit worst M4F instructions" "$max" 300 ;;
        basin3) budget "$law loop implicit worst M4F instructions" "$max" 4000 ;;
        aldana2) budget "$law loop implicit worst M4F instructions" "$max" 10000 ;;
    esac
done < <(awk '$1=="LOOP" && $3=="all" { for (i = 4; i <= NF; i++) { split($i, kv, "="); if (kv[1]=="implicit_max") print $2, kv[2] } }' "$tmp/loops.out")

if [ $quick = 0 ]; then
    # size FEATURES -> "text rodata data bss"
    size_of() {
        (cd "$FW" && cargo build -q --release --locked --target thumbv7em-none-eabihf --bin size --features "$1")
        "$LLVM/llvm-size" -A "$FW_TARGET/thumbv7em-none-eabihf/release/size" \
            | awk '$1==".text"{t=$2} $1==".rodata"{r=$2} $1==".data"{d=$2} $1==".bss"{b=$2} END{print t+0, r+0, d+0, b+0}'
    }
    read -r bt br bd bb < <(size_of "")
    {
        echo
        echo "| law | control() code, .text+.rodata (B) | construction code (B) | RAM .data+.bss (B) |"
        echo "|---|---:|---:|---:|"
        for l in linear3 linear2 basin aldana; do
            read -r ft fr fd fb < <(size_of "size-$l")
            read -r ct cr cd cb < <(size_of "size-$l size-construct-only")
            call=$((ft + fr - ct - cr))
            ctor=$((ct + cr - bt - br))
            ram=$((fd + fb - bd - bb))
            echo "| $l | $call | $ctor | $ram |"
            budget "$l control() code" "$call" 8192
        done
        echo
        echo "Baseline firmware (runtime, semihosting exit, no controller): .text+.rodata = $((bt + br)) B, .data+.bss = $((bd + bb)) B."
    } >>"$tmp/table.md"
    readme="$FW/README.md"
    awk -v tf="$tmp/table.md" '
        /<!-- table:begin -->/ { print; while ((getline l < tf) > 0) print l; skip=1; next }
        /<!-- table:end -->/ { skip=0 }
        !skip { print }' "$readme" >"$tmp/readme" && cp "$tmp/readme" "$readme"
fi
cat "$tmp/table.md"
exit $fail
