#!/usr/bin/env bash
# Creates, with openssl, what a --secure run needs (DDS Security, built-in
# plugins): one certificate authority, one identity (EC P-256 key and
# certificate) per process role and id, and the signed governance and
# permissions documents. Run it again with more robots to add identities:
# what exists is kept, so certificates already handed out stay valid.
#
#   DIR/ca.pem, DIR/ca_key.pem          the CA (identity and permissions CA)
#   DIR/governance.xml, governance.p7s  the domain rules (signed by the CA)
#   DIR/<identity>/cert.pem, key.pem    one identity
#   DIR/<identity>/permissions.xml|p7s  what that identity may read and write
#
# Identities: planner, physics, controller, record, view, replay,
# traffic, plan_request, and robot_1 ... robot_N.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
dir="${RP_CERTS_DIR:-$root/build/certs}"
robots=48
ids=""
days=3650

usage() {
  cat <<EOF
usage: $(basename "$0") [--dir DIR] [--robots N] [--ids FIRST-LAST] [--days D]

  --dir DIR     where to write (default: \$RP_CERTS_DIR or build/certs)
  --robots N    identities robot_1 ... robot_N (default: $robots); ids added
                later with spawn_robot.sh --secure are made on demand
  --ids A-B     also robot_A ... robot_B
  --days D      validity of the CA, identities and permissions (default: $days)

Every rigorpush executable takes --secure --certs DIR; run_experiment.sh
--secure and spawn_robot.sh --secure run this script themselves.
EOF
}

while [ $# -gt 0 ]; do
  case "$1" in
    --dir) dir="$2"; shift 2 ;;
    --robots) robots="$2"; shift 2 ;;
    --ids) ids="$2"; shift 2 ;;
    --days) days="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "make_certs: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for n in "$robots" "$days"; do
  case "$n" in ''|*[!0-9]*) echo "make_certs: --robots and --days take whole numbers, got '$n'" >&2; exit 2 ;; esac
done
first=1
last=0
if [ -n "$ids" ]; then
  first="${ids%-*}"
  last="${ids#*-}"
  for n in "$first" "$last"; do
    case "$n" in ''|*[!0-9]*) echo "make_certs: --ids takes FIRST-LAST (whole numbers), got '$ids'" >&2; exit 2 ;; esac
  done
fi
command -v openssl >/dev/null || { echo "make_certs: openssl not found (apt-get install openssl)" >&2; exit 2; }
mkdir -p "$dir"
umask 077  # keys are private; the rest is made readable below

# Subjects are "CN=<identity>,O=rigorpush": the permissions documents name
# them the same way, and Fast DDS compares the two as X.509 names.
subject() { echo "/O=rigorpush/CN=$1"; }
subject_dn() { echo "CN=$1,O=rigorpush"; }

make_ca() {
  [ -f "$dir/ca.pem" ] && return
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca_key.pem"
  openssl req -x509 -new -sha256 -key "$dir/ca_key.pem" -days "$days" -subj "$(subject "rigorpush CA")" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" \
    -out "$dir/ca.pem" 2>/dev/null
}

# The CA signs the documents itself, so its key usage includes
# digitalSignature (OpenSSL refuses an S/MIME signer without it).
sign() {  # sign IN.xml OUT.p7s: S/MIME, text mode, as Fast DDS verifies it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$dir/ca.pem" -inkey "$dir/ca_key.pem"
}

# Every domain; no unauthenticated participant joins; discovery, liveliness
# and every RTPS message are encrypted, and user data is encrypted once more
# end to end (a relay, such as a Discovery Server, never sees it in the
# clear). Submessage (metadata) protection is left off: rtps_protection
# already covers every submessage on the wire.
make_governance() {
  [ -f "$dir/governance.p7s" ] && return
  cat >"$dir/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign "$dir/governance.xml" "$dir/governance.p7s"
}

# One allow rule: rule publish|subscribe "topic topic ..." [partition ...].
# Each rule is its own <allow_rule>, because Fast DDS checks a partition
# against every criterion of a rule, not only the one that named the topic.
rule() {
  local kind="$1" topics="$2"
  shift 2
  printf '      <allow_rule>\n        <domains><id_range><min>0</min><max>232</max></id_range></domains>\n'
  printf '        <%s>\n          <topics>' "$kind"
  for t in $topics; do printf '<topic>%s</topic>' "$t"; done
  printf '</topics>\n'
  if [ $# -gt 0 ]; then
    printf '          <partitions>'
    for p in "$@"; do printf '<partition>%s</partition>' "$p"; done
    printf '</partitions>\n'
  fi
  printf '        </%s>\n      </allow_rule>\n' "$kind"
}

# What each role may do; a robot's rules name its own id only.
grants() {
  local who="$1"
  case "$who" in
    robot_*)
      rule publish "rp/robot_command rp/gc_request" "$who"
      rule publish "rp/node_report"
      rule subscribe "rp/$who/state rp/$who/gc_reply rp/run_status" ;;
    physics)
      rule publish "rp/world rp/contact rp/robot_*/state rp/node_report"
      rule subscribe "rp/fleet rp/run_status"
      rule subscribe "rp/robot_command" "robot_*" ;;
    controller)
      rule publish "rp/plan_request rp/fleet rp/run_status rp/robot_*/gc_reply"
      rule subscribe "rp/plan_reply rp/world rp/contact rp/node_report"
      rule subscribe "rp/gc_request" "robot_*" ;;
    planner)
      rule publish "rp/plan_reply rp/node_report"
      rule subscribe "rp/plan_request rp/run_status" ;;
    plan_request)
      rule publish "rp/plan_request"
      rule subscribe "rp/plan_reply" ;;
    record|view|traffic)
      rule subscribe "rp/*" "*" ;;
    replay)
      rule publish "rp/*" "*" ;;
    *) echo "make_certs: no such role '$who'" >&2; exit 2 ;;
  esac
}

make_identity() {
  local who="$1" d="$dir/$1"
  [ -f "$d/permissions.p7s" ] && return
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
  openssl req -new -sha256 -key "$d/key.pem" -subj "$(subject "$who")" -out "$d/cert.csr"
  openssl x509 -req -sha256 -days "$days" -in "$d/cert.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca_key.pem" \
    -set_serial "0x$(openssl rand -hex 16)" -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/cert.csr"
  local from to
  from="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
  to="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$who">
      <subject_name>$(subject_dn "$who")</subject_name>
      <validity><not_before>$from</not_before><not_after>$to</not_after></validity>
EOF
    grants "$who"
    cat <<'EOF'
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$d/permissions.xml"
  sign "$d/permissions.xml" "$d/permissions.p7s"
  chmod 644 "$d/cert.pem" "$d/permissions.xml" "$d/permissions.p7s"
}

make_ca
make_governance
chmod 644 "$dir/ca.pem" "$dir/governance.xml" "$dir/governance.p7s"
made=0
for who in planner physics controller record view replay traffic plan_request \
  $(seq -f 'robot_%g' 1 "$robots") $(seq -f 'robot_%g' "$first" "$last"); do
  [ -f "$dir/$who/permissions.p7s" ] && continue
  make_identity "$who"
  made=$((made + 1))
done
echo "make_certs: $dir holds the CA, the governance and $(find "$dir" -name permissions.p7s | wc -l) identities ($made new)"
