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
    internal sealed partial class PredictionJson : IDisposable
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
            if (m_Writer.BytesPending + m_Buffer.Length >= k_FlushBytes) Flush();
        }

        /// <summary>Output is handed on in pieces of about this many bytes: memory stays bounded, and a long file is not written line by line.</summary>
        const int k_FlushBytes = 1 << 16;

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
            WriteName(w, entry);
            if (run == null)
            {
                WriteRejected(w, entry);
                return;
            }
            WriteFields(w, entry, run);
            w.WriteEndObject();
        }

        /// <summary>The <c>index</c> and <c>name</c> every result starts with.</summary>
        public static void WriteName(Utf8JsonWriter w, ScenarioEntry entry)
        {
            w.WriteNumber("index", entry.Index);
            if (entry.Name != null) w.WriteString("name", entry.Name);
            else w.WriteNull("name");
        }

        /// <summary>The rest of a rejected scenario's result, and the end of its object.</summary>
        public static void WriteRejected(Utf8JsonWriter w, ScenarioEntry entry)
        {
            w.WriteString("status", "rejected");
            w.WriteBoolean("hit", false);
            w.WriteString("error", entry.Error);
            w.WriteEndObject();
        }

        /// <summary>The fields of one prediction, from <c>model</c> to <c>collisionDetection</c>, and its <c>contacts</c> when bounces were asked for.</summary>
        public static void WriteFields(Utf8JsonWriter w, ScenarioEntry entry, ModelRun run)
        {
            LandingResult r = run.Result;
            bool hit = run.Hit;
            w.WriteString("model", Names.Of(run.Model));
            w.WriteString("status", Names.Of(r.Status));
            w.WriteBoolean("hit", hit);
            WriteContact(w, entry, r, hit);
            Number(w, "deltaTime", run.Step, true);
            w.WriteString("collisionDetection", Names.Of(run.Settings.CollisionDetection));
            if (run.Bounces == null) return;
            w.WriteString("sequence", Names.Of(run.Bounces.Result.Status));
            w.WriteStartArray("contacts");
            for (int i = 0; i < run.Bounces.Result.Count; i++)
            {
                BounceContact c = run.Bounces.Contacts[i];
                w.WriteStartObject();
                WriteContact(w, entry, c.Contact, true);
                Vector(w, "velocityAfter", c.VelocityAfter, true);
                w.WriteBoolean("bounced", c.Bounced);
                Number(w, "friction", c.Friction, true);
                Number(w, "restitution", c.Restitution, true);
                w.WriteEndObject();
            }
            w.WriteEndArray();
        }

        /// <summary>Where, when and on what a contact happened, and its casts; null geometry unless <paramref name="hit"/>.</summary>
        static void WriteContact(Utf8JsonWriter w, ScenarioEntry entry, in LandingResult r, bool hit)
        {
            Number(w, "time", r.Time, hit);
            if (hit) w.WriteNumber("step", r.Step);
            else w.WriteNull("step");
            Vector(w, "point", r.Point, hit);
            Vector(w, "centerOfMass", r.CenterOfMass, hit);
            Vector(w, "normal", r.Normal, hit);
            Vector(w, "impactVelocity", r.ImpactVelocity, hit);
            Number(w, "surfaceAngle", r.SurfaceAngle, hit);
            w.WriteString("surface", Names.Of(r.Surface));
            int terrain = hit ? entry.World.TerrainIndexOf(r.SurfaceId) : -1;
            if (terrain >= 0) w.WriteNumber("terrainIndex", terrain);
            else w.WriteNull("terrainIndex");
            w.WriteNumber("casts", r.CastCount);
        }

        public static void Number(Utf8JsonWriter w, string name, float value, bool present)
        {
            if (present && FiniteMath.IsFinite(value)) w.WriteNumber(name, value);
            else w.WriteNull(name);
        }

        public static void Vector(Utf8JsonWriter w, string name, Vector2 value, bool present)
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
