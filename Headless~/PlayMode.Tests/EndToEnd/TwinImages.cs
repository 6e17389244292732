using System.Collections.Generic;
using UnityEngine;
using UnityTwin;

namespace Touchdown.Tests.Headless
{
    /// <summary>What the twin would put on screen, as polylines: every enabled LineRenderer's points in world space.</summary>
    public static class TwinImages
    {
        /// <summary>Every active, enabled LineRenderer as (start colour, world points).</summary>
        public static List<(Color Color, Vector3[] Points)> Lines()
        {
            var lines = new List<(Color, Vector3[])>();
            foreach (GameObject go in SceneGraph.Objects)
            {
                LineRenderer line = go.GetComponent<LineRenderer>();
                if (line == null || !line.enabled || !go.activeInHierarchy || line.positionCount < 2)
                    continue;
                var points = new Vector3[line.positionCount + (line.loop ? 1 : 0)];
                for (int i = 0; i < line.positionCount; i++)
                    points[i] = Position(line, i);
                if (line.loop)
                    points[points.Length - 1] = points[0];
                lines.Add((line.startColor, points));
            }
            return lines;
        }

        /// <summary>Every active MeshFilter's triangles in world space with their first vertex's colour.</summary>
        public static List<(Color Color, Vector3[] Triangle)> Meshes()
        {
            var triangles = new List<(Color, Vector3[])>();
            foreach (GameObject go in SceneGraph.Objects)
            {
                MeshFilter filter = go.GetComponent<MeshFilter>();
                if (filter == null || filter.sharedMesh == null || !go.activeInHierarchy)
                    continue;
                Mesh mesh = filter.sharedMesh;
                Vector3[] v = mesh.vertices;
                int[] t = mesh.triangles;
                Color[] c = mesh.colors;
                for (int i = 0; i + 2 < t.Length; i += 3)
                {
                    var tri = new[] { go.transform.TransformPoint(v[t[i]]), go.transform.TransformPoint(v[t[i + 1]]), go.transform.TransformPoint(v[t[i + 2]]) };
                    triangles.Add((c.Length > t[i] ? c[t[i]] : Color.white, tri));
                }
            }
            return triangles;
        }

        static Vector3 Position(LineRenderer line, int index)
        {
            Vector3 p = line.GetPosition(index);
            return line.useWorldSpace ? p : line.transform.TransformPoint(p);
        }
    }
}
