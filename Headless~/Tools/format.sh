#!/usr/bin/env bash
# Applies the layout rules of the repository's .editorconfig (indentation, braces, spacing, final newlines) to every C#
# file of the package and the headless harness: Runtime, Editor, Tests, Samples~ and Headless~, without bin/ or obj/.
# Needs only the .NET SDK; reads no project files (`dotnet format whitespace --folder`), so it takes seconds.
#   bash Headless~/Tools/format.sh                       rewrite the files that break the rules
#   bash Headless~/Tools/format.sh --verify-no-changes   change nothing; fail and list them (what the tests run)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
export DOTNET_CLI_TELEMETRY_OPTOUT=1 DOTNET_NOLOGO=1 DOTNET_SKIP_FIRST_TIME_EXPERIENCE=1
exec dotnet format whitespace . --folder \
  --include Runtime/ Editor/ Tests/ Samples~/ Headless~/ \
  --exclude Headless~/out/ '**/bin/' '**/obj/' \
  "$@"
