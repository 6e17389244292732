using System;
using System.Collections.Generic;
using System.Diagnostics;

namespace Touchdown.PackageTests
{
    /// <summary>
    /// The untracked files and folders git ignores under a package root. A git-URL package is a clone, so it never holds
    /// them (a picture drawn with the CLI, build output), and Unity never imports them: the .meta checks skip them.
    /// </summary>
    public sealed class GitIgnored
    {
        readonly HashSet<string> m_Files;
        readonly List<string> m_Folders;

        GitIgnored(HashSet<string> files, List<string> folders)
        {
            m_Files = files;
            m_Folders = folders;
        }

        /// <summary>
        /// Asks <c>git ls-files --others --ignored --exclude-standard --directory</c> in <paramref name="root"/>. Outside a git
        /// work tree, or without git, nothing is ignored (the checks then see every file, as Unity does in a local folder).
        /// </summary>
        public static GitIgnored In(string root)
        {
            var files = new HashSet<string>(StringComparer.Ordinal);
            var folders = new List<string>();
            string listing = Run(root, "rev-parse", "--show-prefix") == null ? null
                : Run(root, "ls-files", "-z", "--others", "--ignored", "--exclude-standard", "--directory");
            if (listing != null)
            {
                foreach (string path in listing.Split('\0', StringSplitOptions.RemoveEmptyEntries))
                {
                    if (path.EndsWith("/", StringComparison.Ordinal))
                        folders.Add(path);
                    else
                        files.Add(path);
                }
            }
            return new GitIgnored(files, folders);
        }

        /// <summary>True when <paramref name="relative"/> ('/'-separated, relative to the root) is ignored, itself or through a folder.</summary>
        public bool Contains(string relative)
        {
            if (m_Files.Contains(relative))
                return true;
            foreach (string folder in m_Folders)
            {
                if (relative.StartsWith(folder, StringComparison.Ordinal) || relative + "/" == folder)
                    return true;
            }
            return false;
        }

        // Paths printed by ls-files are relative to the working directory, which is the root.
        static string Run(string root, params string[] args)
        {
            var start = new ProcessStartInfo("git")
            {
                WorkingDirectory = root,
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            start.Environment["GIT_CEILING_DIRECTORIES"] = System.IO.Path.GetDirectoryName(System.IO.Path.GetFullPath(root).TrimEnd('/', '\\'));
            foreach (string arg in args)
                start.ArgumentList.Add(arg);
            try
            {
                using (Process git = Process.Start(start))
                {
                    var errors = git.StandardError.ReadToEndAsync();
                    string output = git.StandardOutput.ReadToEnd();
                    git.WaitForExit();
                    errors.Wait();
                    return git.ExitCode == 0 ? output : null;
                }
            }
            catch (System.ComponentModel.Win32Exception)
            {
                return null; // git is not installed
            }
        }
    }
}
