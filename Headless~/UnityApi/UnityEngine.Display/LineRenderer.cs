using System;

namespace UnityEngine
{
    // Scripting Reference: LineRenderer. SetPositions ignores entries past positionCount, so a larger buffer is fine.
    // The NativeArray/NativeSlice overloads of SetPositions are not declared (no Vector3[] call can bind to them).
    // Twin: the positions are kept (UnityTwin image tools draw them).
    public partial class LineRenderer : Renderer
    {
        Vector3[] m_Positions = new Vector3[0];
        int m_PositionCount;

        public int positionCount
        {
            get => m_PositionCount;
            set
            {
                m_PositionCount = Math.Max(0, value);
                if (m_Positions.Length < m_PositionCount)
                    Array.Resize(ref m_Positions, m_PositionCount);
            }
        }
        public bool useWorldSpace { get; set; } = true;
        public void SetPositions(Vector3[] positions)
        {
            if (positions == null)
                return;
            Array.Copy(positions, m_Positions, Math.Min(positions.Length, m_PositionCount));
        }

        public Vector3 GetPosition(int index) => index >= 0 && index < m_PositionCount ? m_Positions[index] : Vector3.zero;
    }
}
