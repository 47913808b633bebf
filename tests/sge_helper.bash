# SPDX-License-Identifier: GPL-3.0-or-later
# A one-node Grid Engine on this machine for the tests: the cell Debian's packages made at
# install (make deps), its qmaster and execd started here (there is no init system), root allowed to
# run jobs, this host an execution and submit host with a queue of its CPUs, and a scheduler
# that looks every second.
#
#   sge_up DIR     start it (skips the test file when Grid Engine or root is missing)
#   sge_down DIR   stop it

sge_up() {
  local d=$1 host
  export SGE_ROOT=${SGE_ROOT:-/var/lib/gridengine} SGE_CELL=${SGE_CELL:-default}
  for p in qsub qconf qstat qdel qacct; do command -v "$p" >/dev/null || skip "no $p (make deps installs gridengine-*)"; done
  [ -x /usr/sbin/sge_qmaster ] && [ -x /usr/lib/gridengine/sge_execd ] || skip "no sge_qmaster or sge_execd (make deps)"
  [ -f "$SGE_ROOT/$SGE_CELL/common/act_qmaster" ] || skip "no Grid Engine cell in $SGE_ROOT/$SGE_CELL (make deps)"
  [ "$(id -u)" -eq 0 ] || skip "the Grid Engine daemons run as root here"
  host=$(hostname)
  mkdir -p "$d"
  # the clients are refused unless the host's name maps to the address they come from
  echo "$host localhost" > "$SGE_ROOT/$SGE_CELL/common/host_aliases"
  pgrep -x sge_qmaster > /dev/null || /usr/sbin/sge_qmaster
  for _ in $(seq 300); do qconf -sh > /dev/null 2>&1 && break; sleep 0.1; done
  qconf -sh > /dev/null 2>&1 || { echo "sge_qmaster did not come up: $(tail -3 /var/spool/gridengine/qmaster/messages)" >&2; return 1; }
  (
    cd "$d"
    qconf -sconf global | sed -e 's/^min_uid .*/min_uid 0/' -e 's/^min_gid .*/min_gid 0/' \
      -e 's/^load_report_time .*/load_report_time 00:00:01/' > global
    qconf -Mconf global >> log 2>&1
    qconf -ssconf | sed -e 's/^schedule_interval .*/schedule_interval 0:0:1/' -e 's/^flush_submit_sec .*/flush_submit_sec 1/' \
      -e 's/^flush_finish_sec .*/flush_finish_sec 1/' > sched
    qconf -Msconf sched >> log 2>&1
    qconf -se "$host" > /dev/null 2>&1 || {
      printf 'hostname %s\nload_scaling NONE\ncomplex_values NONE\nuser_lists NONE\nxuser_lists NONE\nprojects NONE\nxprojects NONE\nusage_scaling NONE\nreport_variables NONE\n' "$host" > exechost
      qconf -Ae exechost >> log 2>&1
    }
    qconf -ss 2>/dev/null | grep -qx "$host" || qconf -as "$host" >> log 2>&1
    qconf -sq glossa.q > /dev/null 2>&1 || {
      qconf -sq | sed -e 's/^qname .*/qname glossa.q/' -e "s/^hostlist .*/hostlist $host/" -e "s/^slots .*/slots $(nproc)/" \
        -e 's/^pe_list .*/pe_list NONE/' -e 's|^shell .*|shell /bin/bash|' -e 's/^shell_start_mode .*/shell_start_mode unix_behavior/' > glossa.q
      qconf -Aq glossa.q >> log 2>&1
    }
    # a loaded machine (the tests beside this one) must not put the queue in alarm and stop it
    qconf -rattr queue load_thresholds NONE glossa.q >> log 2>&1
  )
  mkdir -p /var/spool/gridengine/execd
  chown sgeadmin /var/spool/gridengine/execd 2>/dev/null || true
  pgrep -x sge_execd > /dev/null || /usr/lib/gridengine/sge_execd
  # up when the queue instance has reported its load (no 'a'larm or 'u'nknown state)
  for _ in $(seq 300); do
    qstat -f -q glossa.q 2>/dev/null | awk -v q="glossa.q@$host" '$1 == q && NF == 5 { ok = 1 } END { exit !ok }' && return 0
    sleep 0.1
  done
  echo "Grid Engine did not come up: $(qstat -f 2>&1 | tail -3)" >&2
  return 1
}

sge_down() {
  local p pid
  for p in sge_execd sge_qmaster; do
    pid=$(pgrep -x "$p") || continue
    kill $pid 2>/dev/null || true
    for _ in $(seq 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
  done
}
