# vendor.sh - sourced by the build scripts: sets `vendor` to the folder of
# vendored sources (../shared/vendor/README.md beside the clone).  SL_VENDOR
# names it; else ../shared/vendor beside this clone; else, in a git
# worktree, beside its main clone.  Only read, never written.
# Needs `here`, the clone's top folder.
vendor=${SL_VENDOR:-$here/../shared/vendor}
if [ -z "${SL_VENDOR:-}" ] && [ ! -d "$vendor" ] &&
   common=$(git -C "$here" rev-parse --path-format=absolute --git-common-dir 2>/dev/null); then
  vendor=$(dirname "$common")/../shared/vendor
fi
