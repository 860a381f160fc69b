#!/usr/bin/env bash
# Run a script of the checkout in the chroot's Blender 5.2 (headless), with the checkout
# bind-mounted at /mnt/shading_lab-<hash of its path> (one mount per checkout, so two
# checkouts can run at once):  .ci/blender-5.2.sh SCRIPT [ARGS...]
set -euo pipefail
SID_ROOT=${SID_ROOT:-/opt/sid}
here=$(cd "$(dirname "$0")/.." && pwd)
MOUNT=/mnt/shading_lab-$(echo "$here" | md5sum | cut -c1-8)
script=$1; shift
mountpoint -q "$SID_ROOT/proc" || mount -t proc proc "$SID_ROOT/proc"
mkdir -p "$SID_ROOT$MOUNT"
mounted_here=0
if ! mountpoint -q "$SID_ROOT$MOUNT"; then
  mount --bind "$here" "$SID_ROOT$MOUNT"; mounted_here=1
fi
cleanup() { if [ "$mounted_here" = 1 ]; then umount "$SID_ROOT$MOUNT" && rmdir "$SID_ROOT$MOUNT"; fi; }
trap cleanup EXIT
user_dir=$(chroot "$SID_ROOT" mktemp -d /tmp/shading-lab-user.XXXXXX)
set +e
chroot "$SID_ROOT" env -i HOME=/root PATH=/usr/bin:/bin PYTHONPATH=/opt/site \
  BLENDER_USER_RESOURCES="$user_dir" ${CI:+CI=$CI} \
  sh -c "cd $MOUNT && exec blender -b --factory-startup --python-use-system-env --python-exit-code 1 -P $script -- \"\$@\"" \
  blender "$@"
status=$?
rm -rf "$SID_ROOT$user_dir"
exit $status
