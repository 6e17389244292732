using System;
using System.IO;
using System.Numerics;
using System.Text;
using System.Text.Encodings.Web;
using System.Text.Json;

namespace Touchdown.Cli
{
    /// <summary>
    /// Writes the <c>predict</c> output one scenario at a time (so a long file never sits in memory): one object per scenario,
    /// floats in shortest round-trip form (the exact float the core returned). Geometric fields are null unless <c>hit</c> is
    /// true; rejected scenarios carry <c>status: "rejected"</c> and the error. The output depends only on the input.
    /// </summary>
    internal sealed class PredictionJson : IDisposable
    {
        readonly TextWriter m_Output;
        readonly MemoryStream m_Buffer = new MemoryStream();
        readonly Utf8JsonWriter m_Writer;

        /// <summary>Starts the document: <c>{"source": ..., "results": [</c>.</summary>
        public PredictionJson(TextWriter output, string source)
        {
            m_Output = output;
            m_Writer = new Utf8JsonWriter(m_Buffer, new JsonWriterOptions { Indented = true, Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping });
            m_Writer.WriteStartObject();
            m_Writer.WriteString("source", source);
            m_Writer.WriteStartArray("results");
        }

        /// <summary>Writes one scenario's result; <paramref name="run"/> is null when the scenario was rejected.</summary>
        public void Write(ScenarioEntry entry, ModelRun run)
        {
            WriteEntry(m_Writer, entry, run);
            Flush();
        }

        /// <summary>Closes the document and ends it with a line break.</summary>
        public void Dispose()
        {
            m_Writer.WriteEndArray();
            m_Writer.WriteEndObject();
            Flush();
            m_Output.WriteLine();
            m_Writer.Dispose();
        }

        void Flush()
        {
            m_Writer.Flush();
            m_Output.Write(Encoding.UTF8.GetString(m_Buffer.GetBuffer(), 0, (int)m_Buffer.Length));
            m_Buffer.SetLength(0);
        }

        static void WriteEntry(Utf8JsonWriter w, ScenarioEntry entry, ModelRun run)
        {
            w.WriteStartObject();
            w.WriteNumber("index", entry.Index);
            if (entry.Name != null) w.WriteString("name", entry.Name);
            else w.WriteNull("name");
            if (run == null)
            {
                w.WriteString("status", "rejected");
                w.WriteBoolean("hit", false);
                w.WriteString("error", entry.Error);
                w.WriteEndObject();
                return;
            }
            LandingResult r = run.Result;
            bool hit = run.Hit;
            w.WriteString("model", Names.Of(run.Model));
            w.WriteString("status", Names.Of(r.Status));
            w.WriteBoolean("hit", hit);
            Number(w, "time", r.Time, hit);
            if (hit) w.WriteNumber("step", r.Step);
            else w.WriteNull("step");
            Vector(w, "point", r.Point, hit);
            Vector(w, "bodyPosition", r.BodyPosition, hit);
            Vector(w, "normal", r.Normal, hit);
            Vector(w, "impactVelocity", r.ImpactVelocity, hit);
            Number(w, "surfaceAngle", r.SurfaceAngle, hit);
            w.WriteString("surface", Names.Of(r.Surface));
            if (hit && r.SurfaceId > 0) w.WriteNumber("terrainIndex", r.SurfaceId - 1);
            else w.WriteNull("terrainIndex");
            w.WriteNumber("casts", r.CastCount);
            Number(w, "deltaTime", run.Step, true);
            w.WriteString("collisionDetection", Names.Of(run.Settings.CollisionDetection));
            w.WriteEndObject();
        }

        static void Number(Utf8JsonWriter w, string name, float value, bool present)
        {
            if (present && FiniteMath.IsFinite(value)) w.WriteNumber(name, value);
            else w.WriteNull(name);
        }

        static void Vector(Utf8JsonWriter w, string name, Vector2 value, bool present)
        {
            if (!present || !FiniteMath.IsFinite(value))
            {
                w.WriteNull(name);
                return;
            }
            w.WriteStartArray(name);
            w.WriteNumberValue(value.X);
            w.WriteNumberValue(value.Y);
            w.WriteEndArray();
        }
    }
}
