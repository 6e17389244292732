using System;
using System.Collections;
using System.Collections.Generic;
using UnityEngine;

namespace UnityTwin
{
    /// <summary>
    /// Unity's player loop, one frame per <see cref="Frame"/>: Start for scripts not yet started; then, while the fixed clock is
    /// behind the frame clock, one fixed step each (Start, FixedUpdate in execution order, the physics step when
    /// <c>Physics2D.simulationMode</c> is FixedUpdate with its collision messages, then coroutines waiting for WaitForFixedUpdate);
    /// the physics step of SimulationMode2D.Update; Update; coroutines waiting on <c>yield return null</c>; LateUpdate; and the
    /// destroys of the frame. Each frame lasts <see cref="FrameDeltaTime"/> (default: one fixed step).
    /// </summary>
    public static class PlayerLoop
    {
        static readonly List<Coroutine> s_WaitingFrame = new List<Coroutine>();
        static readonly List<Coroutine> s_WaitingFixed = new List<Coroutine>();
        static readonly List<MonoBehaviour> s_Snapshot = new List<MonoBehaviour>();

        /// <summary>Length of the next frames (seconds); 0 or less means one fixed step per frame.</summary>
        public static float FrameDeltaTime { get; set; }

        /// <summary>Frames started since <see cref="ResetWorld"/> (the running frame included).</summary>
        public static int FrameCount { get; private set; }

        /// <summary>Fixed steps run since <see cref="ResetWorld"/>.</summary>
        public static int FixedStepCount { get; private set; }

        /// <summary>Called after each fixed step's physics and collision messages (before waiting coroutines resume).</summary>
        public static event Action AfterFixedStep;

        /// <summary>Called at the end of every frame, after LateUpdate and the frame's destroys.</summary>
        public static event Action EndOfFrame;

        /// <summary>Runs one frame.</summary>
        public static void Frame()
        {
            float frame = FrameDeltaTime > 0f ? FrameDeltaTime : Time.fixedDeltaTime;
            FrameCount++; // Unity counts a frame from its start (Time.frameCount)
            SendStarts();
            Time.s_DeltaTime = frame;
            Time.s_Time += frame;
            double h = Time.fixedDeltaTime;
            while (Time.s_FixedTime + h <= Time.s_Time + 1e-9)
                FixedStep(h);
            if (Physics2D.simulationMode == SimulationMode2D.Update)
                PhysicsBridge.Simulate(frame, Physics2D.AllLayers);
            SendStarts();
            SendAll("Update");
            Resume(s_WaitingFrame);
            SendAll("LateUpdate");
            SceneGraph.FlushDestroys();
            Keys.EndFrame();
            EndOfFrame?.Invoke();
        }

        /// <summary>Runs <paramref name="frames"/> frames.</summary>
        public static void Frames(int frames)
        {
            for (int i = 0; i < frames; i++)
                Frame();
        }

        /// <summary>
        /// Runs a coroutine (a [UnityTest] body) to its end on this loop: it starts at once, <c>yield return null</c> resumes it after
        /// the next frame's Update, <c>WaitForFixedUpdate</c> after the next fixed step, a nested IEnumerator runs to its end first.
        /// </summary>
        /// <param name="routine">The coroutine.</param>
        /// <param name="maxFrames">Frames after which it is abandoned with an exception (a test that never ends).</param>
        public static void Run(IEnumerator routine, int maxFrames = 100000)
        {
            var coroutine = new Coroutine(routine);
            coroutine.Step();
            int frames = 0;
            while (!coroutine.Done)
            {
                if (coroutine.Failure != null)
                    break;
                if (++frames > maxFrames)
                    throw new TimeoutException($"The coroutine did not finish within {maxFrames} frames.");
                if (coroutine.WaitsForFixedUpdate)
                    s_WaitingFixed.Add(coroutine);
                else
                    s_WaitingFrame.Add(coroutine);
                while (!coroutine.Resumed)
                    Frame();
                coroutine.Resumed = false;
            }
            s_WaitingFixed.Remove(coroutine);
            s_WaitingFrame.Remove(coroutine);
            if (coroutine.Failure != null)
                System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(coroutine.Failure).Throw();
        }

        /// <summary>
        /// Puts the twin back to a fresh player: every GameObject destroyed, clocks at 0, Physics2D and Time settings at Unity's
        /// defaults, logs and draw records cleared. The PlayMode test harness calls it before each test.
        /// </summary>
        public static void ResetWorld()
        {
            SceneGraph.Clear();
            Messages.Clear();
            s_WaitingFixed.Clear();
            s_WaitingFrame.Clear();
            Time.s_Time = 0.0;
            Time.s_FixedTime = 0.0;
            Time.s_DeltaTime = 0f;
            Time.s_FixedDeltaTime = 0.02f;
            Time.s_InFixedTimeStep = false;
            FrameDeltaTime = 0f;
            FrameCount = 0;
            FixedStepCount = 0;
            AfterFixedStep = null;
            EndOfFrame = null;
            EditorCalls.IsPlaying = true;
            PhysicsBridge.Reset();
            Keys.Reset();
            Gizmos.ResetState();
            UnityEditor.Handles.ResetState();
            LogCapture.Clear();
            DrawRecorder.Clear();
        }

        static void FixedStep(double h)
        {
            Time.s_FixedTime += h;
            Time.s_InFixedTimeStep = true;
            try
            {
                SendStarts();
                SendAll("FixedUpdate");
                if (Physics2D.simulationMode == SimulationMode2D.FixedUpdate)
                    PhysicsBridge.Simulate((float)h, Physics2D.AllLayers);
                FixedStepCount++;
                AfterFixedStep?.Invoke();
                Resume(s_WaitingFixed);
            }
            finally
            {
                Time.s_InFixedTimeStep = false;
            }
        }

        static void SendStarts()
        {
            Snapshot();
            foreach (MonoBehaviour b in s_Snapshot)
            {
                if (!b.m_Started && b.isActiveAndEnabled)
                {
                    b.m_Started = true;
                    Messages.Send(b, "Start");
                }
            }
        }

        static void SendAll(string message)
        {
            Snapshot();
            foreach (MonoBehaviour b in s_Snapshot)
            {
                if (b.m_Started && b.isActiveAndEnabled)
                    Messages.Send(b, message);
            }
        }

        static void Snapshot()
        {
            s_Snapshot.Clear();
            s_Snapshot.AddRange(Messages.Behaviours);
        }

        static void Resume(List<Coroutine> waiting)
        {
            if (waiting.Count == 0)
                return;
            var due = waiting.ToArray();
            waiting.Clear();
            foreach (Coroutine c in due)
            {
                c.Step();
                c.Resumed = true;
            }
        }

        // A coroutine with nested IEnumerators flattened onto a stack.
        sealed class Coroutine
        {
            readonly Stack<IEnumerator> m_Stack = new Stack<IEnumerator>();

            public Coroutine(IEnumerator routine) => m_Stack.Push(routine);

            public bool Done => m_Stack.Count == 0;
            public bool WaitsForFixedUpdate;
            public bool Resumed;
            public Exception Failure;

            public void Step()
            {
                try
                {
                    while (m_Stack.Count > 0)
                    {
                        IEnumerator top = m_Stack.Peek();
                        if (!top.MoveNext())
                        {
                            m_Stack.Pop();
                            continue;
                        }
                        object current = top.Current;
                        if (current is IEnumerator nested)
                        {
                            m_Stack.Push(nested);
                            continue;
                        }
                        WaitsForFixedUpdate = current is WaitForFixedUpdate;
                        return;
                    }
                }
                catch (Exception e)
                {
                    Failure = e;
                    m_Stack.Clear();
                }
            }
        }
    }
}
