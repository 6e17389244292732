using System.Collections.Generic;
using UnityEngine;

namespace Touchdown.Tests.Headless
{
    /// <summary>A script on the body that records every OnCollisionEnter2D the twin's Box2D sends: when, with what and where.</summary>
    public sealed class ContactRecorder : MonoBehaviour
    {
        /// <summary>One Enter message.</summary>
        public struct Entry
        {
            /// <summary>The Simulate call (1-based, counted by the test) or fixed step during which it was sent.</summary>
            public int Step;
            /// <summary>The collider touched.</summary>
            public Collider2D Other;
            /// <summary>Mean of the contact points.</summary>
            public Vector2 Point;
            /// <summary>Contact normal (from the other collider toward the body).</summary>
            public Vector2 Normal;
        }

        /// <summary>Set by the test before each step: the number of the step about to run.</summary>
        public int CurrentStep;

        /// <summary>Every Enter, in order.</summary>
        public readonly List<Entry> Entries = new List<Entry>();

        void OnCollisionEnter2D(Collision2D collision)
        {
            Vector2 sum = Vector2.zero;
            for (int i = 0; i < collision.contactCount; i++)
                sum += collision.GetContact(i).point;
            Entries.Add(new Entry
            {
                Step = CurrentStep,
                Other = collision.collider,
                Point = collision.contactCount > 0 ? sum / collision.contactCount : new Vector2(float.NaN, float.NaN),
                Normal = collision.contactCount > 0 ? collision.GetContact(0).normal : Vector2.zero,
            });
        }
    }
}
